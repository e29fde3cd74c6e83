#pragma once
// What one frame draws: the robot's segment meshes placed by forward kinematics in the world
// (ground) frame, and the overlays (foot traces, contact markers, support polygon).
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/render_config.h"
#include "mesh/robot_meshes.h"
#include "model/model.h"
#include "render/robot_pose.h"

namespace blaberus::render {

struct DrawItem {
  std::shared_ptr<const mesh::TriangleMesh> mesh;
  Eigen::Affine3d world = Eigen::Affine3d::Identity();  // mesh -> world (may mirror)
  std::array<float, 3> colour{0.7f, 0.7f, 0.7f};
};

// The robot placed in the world at one pose.
struct PlacedRobot {
  std::vector<DrawItem> items;
  std::vector<Eigen::Vector3d> feet;   // foot points per leg (canonical order), world
  std::vector<bool> in_contact;        // per leg
  Eigen::AlignedBox3d bounds;          // of every drawn vertex
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();  // world <- body as drawn
};

// Places the robot: segment frames from forward kinematics, each segment's mesh with its
// offset; with pose.rest_on_ground the lowest vertex ends at z = 0. Contact: the pose's own
// flags, else the foot mesh within `contact_height` of the ground.
PlacedRobot place_robot(const model::Model& m, const mesh::RobotMeshes& meshes, const RobotPose& pose, double contact_height);

struct Overlays {
  std::vector<std::vector<Eigen::Vector3d>> traces;  // per leg, oldest first
  std::vector<Eigen::Vector3d> contacts;             // on the ground
  std::vector<Eigen::Vector3d> support_polygon;      // convex, counter-clockwise, on the ground
  std::string label;                                 // e.g. "t = 1.200 s"
};

struct Scene {
  PlacedRobot robot;
  Overlays overlays;
  // Where the ground square is laid (default: the frame box). A camera that stays put over a
  // whole video sets the box it frames, so the ground does not grow under it frame by frame.
  std::optional<Eigen::AlignedBox3d> ground_box;
  // What a preset camera frames: the robot and its traces.
  Eigen::AlignedBox3d frame_box() const;
};

// The 2-D convex hull (x, y) of points, counter-clockwise, at z = 0 (Andrew's monotone chain).
std::vector<Eigen::Vector3d> support_polygon(const std::vector<Eigen::Vector3d>& points);

// Colours of the six legs' traces, canonical order.
std::array<float, 3> leg_colour(std::size_t leg);

// The feet along a timeline, sampled `step` apart from its start, kept as they are asked for:
// a video's frames share the samples instead of placing the robot again at every earlier
// time for every frame.
class FootTraces {
 public:
  FootTraces(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, double step, double contact_height);
  // Each foot's path from the timeline's start up to t: the samples before t, then `at_t`
  // (the robot placed at t).
  std::vector<std::vector<Eigen::Vector3d>> until(double t, const PlacedRobot& at_t);

 private:
  const model::Model& m_;
  const mesh::RobotMeshes& meshes_;
  const Timeline& tl_;
  double step_, contact_height_;
  std::vector<std::vector<Eigen::Vector3d>> samples_;  // per sample, per leg
};

// A scene at time t of a timeline: the pose, contact markers and support polygon of that
// moment, foot traces sampled from the timeline's start up to t (`trace_step` apart).
Scene scene_at(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, double t,
               const dsl::OverlayConfig& ov, double trace_step);
// The same with traces from `traces` (made for the same timeline and contact height).
Scene scene_at(const model::Model& m, const mesh::RobotMeshes& meshes, const Timeline& tl, double t,
               const dsl::OverlayConfig& ov, FootTraces& traces);

}  // namespace blaberus::render
