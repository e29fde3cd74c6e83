#pragma once
// Which mesh draws each segment of a robot file (the `meshes:` key): a file assimp reads, where
// it sits in the segment's frame, the length one mesh unit stands for, and its colour.
// Segment frames are documented in kinematics/segment_frames.h and meshes/README.md.
#include <array>
#include <map>
#include <optional>
#include <string>

#include "dsl/archive.h"

namespace blaberus::dsl {

// A rigid transform from the mesh file's frame to the segment's frame: rotate (roll about x,
// then pitch about y, then yaw about z, all about the segment's fixed axes), then translate.
struct MeshOffsetConfig {
  std::array<Length, 3> translation{};
  std::array<Angle, 3> rotation{};  // roll, pitch, yaw
  template <class A>
  void visit(A& a) {
    a.field("translation", translation, "where the mesh origin sits in the segment frame", {.min = "-10 m", .max = "10 m"});
    a.field("rotation", rotation, "roll, pitch, yaw of the mesh about the segment's x, y, z axes (applied in that order)", {.min = "-360 deg", .max = "360 deg"});
  }
};

struct MeshConfig {
  std::string file;
  MeshOffsetConfig offset;
  Length unit = Length{1.0};
  std::array<double, 3> colour{0.72, 0.72, 0.75};
  template <class A>
  void visit(A& a) {
    a.field("file", file, "mesh file (STL, OBJ, PLY, glTF, ... anything assimp reads), relative to the file that names it", {.required = true});
    a.field("offset", offset, "transform from the mesh's frame to the segment's frame");
    a.field("unit", unit, "length of one mesh unit: 1 mm for a CAD export in millimetres, 1 in for inches", {.min = "0.001 mm", .max = "10 m"});
    a.field("colour", colour, "red, green, blue in 0..1", {.min = "0", .max = "1"});
  }
};

// body: the exoskeleton frame in the body frame; legs: leg type (front, middle, rear) ->
// segment (gamma_link, coxa_I, coxa_II, femur, tibia, foot) -> mesh, right-side leg (the left
// legs draw its mirror image). A segment without an entry is drawn with its generated mesh.
struct RobotMeshesConfig {
  std::optional<MeshConfig> body;
  std::map<std::string, std::map<std::string, MeshConfig>> legs;
  template <class A>
  void visit(A& a) {
    a.field("body", body, "mesh of the body (exoskeleton frame), in the body frame");
    a.field("legs", legs, "leg type -> segment (gamma_link, coxa_I, coxa_II, femur, tibia, foot) -> mesh, for the right-side leg");
  }
};

}  // namespace blaberus::dsl
