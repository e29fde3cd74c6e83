#pragma once
// The pose file format (scenarios/poses/*.yaml): read by model/pose.h, drawn by `blaberus render`,
// and the start pose of a walking run (walking.initial.pose).
#include <map>
#include <optional>
#include <string>

#include "dsl/archive.h"
#include "dsl/quantity_types.h"

namespace blaberus::dsl {

// A pose file: joint angles (engine convention) by leg (RF ... LR) or by leg type (front, middle,
// rear: both sides, the left mirrored by the sign rule). Joints not named are 0.
struct PoseConfig {
  int schema_version = 1;
  std::string name;
  std::string description;
  std::optional<Length> body_height;
  std::map<std::string, std::map<std::string, Angle>> legs;
  std::string convention = "engine";  // checked by model/pose.cpp (model/angle_convention.h)
  template <class A>
  void visit(A& a) {
    a.field("schema_version", schema_version, "pose file format version", {.min = "1", .max = "1"});
    a.field("name", name, "pose name");
    a.field("description", description, "free text");
    a.field("body_height", body_height, "body origin above the ground; default: the robot's lowest point rests on the ground", {.min = "0 m", .max = "10 m"});
    a.field("legs", legs, "leg (RF, RM, RR, LF, LM, LR) or leg type (front, middle, rear) -> joint -> angle");
    a.field("convention", convention, "the angles' convention: engine (default) | appendix (front gamma from the designed coxa direction) | yobotics | cockroach (equation 46)");
  }
};

}  // namespace blaberus::dsl
