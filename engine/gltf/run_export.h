#pragma once
// A finished run as an animated binary glTF 2.0 file (.glb): the robot's node tree
// (gltf/robot_rig.h) with the run's own meshes, one animation sampled at the run's log rate
// from the recorded joint angles and body pose (read as `blaberus render RUN --at T` reads them,
// render::recorded_timeline), and optionally the ground and the recorded foot paths. Metres;
// everything hangs under one node "world" that turns the engine's z-up world frame into glTF's
// y-up one (x stays forward), so Blender and three.js show the robot upright. No extensions.
#include <optional>
#include <string>
#include <vector>

#include "record/signal_table.h"
#include "render/run_robot.h"

namespace blaberus::gltf {

struct ExportOptions {
  std::optional<double> from, to;  // [s] run time; default the run's first and last sample
  bool ground = false;             // a ground plane, or the run's terrain when it had one
  bool foot_paths = false;         // leg.<LEG>.foot.x|y|z as line strips in the world
  std::optional<double> max_rate;  // [Hz] keyframes at most this often (report.html's replay); default every logged row
};

struct ExportSummary {
  double start = 0, end = 0;  // [s] the exported window (animation time 0 is `start`)
  std::size_t samples = 0;    // animation keyframes per channel
  std::size_t nodes = 0, channels = 0, triangles = 0;
  std::string ground;         // what --ground drew, for the command's output
};

// The model's joint angle signals (joint.<LEG>.<joint>.q) the run does not record, in model order.
std::vector<std::string> missing_joint_angles(const model::Model& m, const record::SignalTable& signals);

// InputError (exit 2) when the run records no joint angle, lacks one of the model's joints or,
// with foot_paths, a foot signal (naming the signals file and the missing signals), or when the
// window is empty or outside the run (naming --from / --to).
std::string export_run_glb(const render::RunRobot& run, const record::SignalTable& signals, const ExportOptions& opt,
                           ExportSummary* summary = nullptr);

}  // namespace blaberus::gltf
