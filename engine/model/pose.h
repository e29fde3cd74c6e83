#pragma once
// A whole-robot pose from a pose file (dsl/pose_config.h): every leg's joint angles and, if the
// file gives it, the body's height. The walking task starts from one; `blaberus render` draws one.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dsl/archive.h"
#include "dsl/pose_config.h"
#include "model/model.h"

namespace blaberus::model {

struct Pose {
  std::vector<std::vector<double>> q;  // per leg (canonical order), the leg's joints [rad]
  std::optional<double> body_height;   // body origin above the ground [m]
  std::vector<double> joint_vector() const;  // every joint in model order
};

// Unknown legs, leg types or joints are InputErrors naming the file and key.
Pose load_pose(const Model& m, const std::filesystem::path& file);
Pose pose_from_config(const Model& m, const dsl::PoseConfig& c, const dsl::SourceMap& sources, const std::string& file);

}  // namespace blaberus::model
