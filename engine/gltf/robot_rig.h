#pragma once
// The robot as a tree of rigid frames, the shape a glTF node hierarchy needs: the body, then per
// leg its BC joint and one node per joint (its rotation the only thing that moves) and one node
// per segment (a leaf holding the segment's mesh), in the order of the model's chain
// (kinematics/segment_frames.h). Names: "body", "<LEG>", "<LEG>_<joint>", "<LEG>_<segment>".
//
// glTF nodes are rigid transforms, and a mirrored node would flip its meshes' winding and its
// joints' sense of rotation in every viewer. So left legs are built as the URDF export builds
// them: the right-side chain conjugated by the y mirror M (vectors M v; a rotation about x or z
// by the negated angle, about y by the same), a proper chain that holds the same points, and
// their meshes are the mirror images (M applied to the vertices, the winding flipped).
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/segment_frames.h"
#include "model/model.h"
#include "render/robot_pose.h"

namespace blaberus::gltf {

struct RigNode {
  std::string name;
  int parent = -1;  // index into Rig::nodes; -1 for the body (the root)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // in the parent's frame, constant
  // Static nodes: their rotation. Joint nodes: the fixed rotation before the joint's own
  // (the chain's fixed links between the previous joint and this one).
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  int leg = -1;    // the leg of a joint or segment node
  int joint = -1;  // joint nodes: the joint's index in its leg
  model::Axis axis = model::Axis::Z;  // joint nodes: the axis in the node's frame
  double offset = 0.0;                // joint nodes: the chain's fixed offset added to the angle
  std::optional<kinematics::Segment> segment;  // segment nodes
};

struct Rig {
  std::vector<RigNode> nodes;  // parents before children; nodes[0] is the body
};

Rig build_rig(const model::Model& m);

// The rotation of a joint node at the leg's joint angle q [rad] (engine convention).
Eigen::Quaterniond joint_rotation(const model::Model& m, const RigNode& n, double q);

// The mesh frame -> segment frame map of a leg's segment mesh in the rig: the mesh's offset,
// mirrored for left legs (so it is improper there: the caller flips the triangles' winding).
Eigen::Affine3d mesh_to_rig_segment(const model::LegModel& leg, const Eigen::Affine3d& offset);

}  // namespace blaberus::gltf
