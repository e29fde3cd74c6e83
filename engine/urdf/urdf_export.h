#pragma once
// The robot model as URDF, for ROS tools (RViz, Gazebo): one link per rigid body (the body,
// and per leg one link per joint plus the foot), revolute joints with the active ROM set's
// limits, inertias from the robot file, and the segment meshes as visuals and collisions.
#include <string>

#include "mesh/robot_meshes.h"
#include "model/model.h"

namespace blaberus::urdf {

struct UrdfOptions {
  // Mesh files are written as file:// URIs of their absolute paths; with a prefix such as
  // "package://robot5_description/meshes/" they become prefix + file name.
  std::string mesh_prefix;
  double effort = 10.0;   // [N m] joint effort limit (the seed gives no per-joint figure)
  double velocity = 6.0;  // [rad/s] joint velocity limit
};

std::string export_urdf(const model::Model& m, const mesh::RobotMeshes& meshes, const UrdfOptions& opt = {});

}  // namespace blaberus::urdf
