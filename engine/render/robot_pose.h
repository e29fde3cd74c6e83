#pragma once
// A whole-robot pose for drawing: every leg's joint angles, where the body is, and which feet
// are known to be on the ground; from a pose file, a recorded run, or a task's own motion.
#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "dsl/render_config.h"
#include "model/model.h"
#include "model/pose.h"
#include "record/signal_table.h"

namespace blaberus::render {

struct RobotPose {
  std::vector<std::vector<double>> q;  // per leg (canonical order), the leg's joints [rad]
  // world <- body. When `rest_on_ground` is set the scene moves the body up or down so the
  // robot's lowest point touches the ground (z = 0); the rest of `body` still applies.
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  bool rest_on_ground = true;
  std::vector<int> contact;  // per leg: 1 on the ground, 0 in the air, -1 unknown (use height)
};

RobotPose zero_pose(const model::Model& m);
// Every joint at the middle of its range in the model's active ROM set.
RobotPose rom_mid_pose(const model::Model& m);

// A pose file (read by model::load_pose) as a drawing: resting on the ground unless the file
// gives a body height.
RobotPose load_pose(const model::Model& m, const std::filesystem::path& file);
RobotPose from_model_pose(const model::Model& m, const model::Pose& pose);

// Poses at any time of a motion: what a task hands the renderer.
struct Timeline {
  double start = 0.0, end = 0.0;  // [s]
  std::function<RobotPose(double)> pose;
};

// A finished run's motion from its recorded signals (record/signal_scheme.h, the README's table):
//   joint.<LEG>.<joint>.q [rad]  joint angles; a joint that is not recorded stays at 0
//   body.x, body.y, body.z [m], body.roll, body.pitch, body.yaw [rad]  body pose (optional;
//                              without body.z the robot rests on the ground)
//   leg.<LEG>.contact [1]     foot contact, > 0.5 means on the ground (optional)
// Values are interpolated linearly between samples. InputError if the run records no joint angle.
Timeline recorded_timeline(const model::Model& m, const record::SignalTable& signals);

}  // namespace blaberus::render
