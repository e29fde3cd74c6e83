#pragma once
// The meshes that draw a robot: per segment a triangle mesh in its segment frame (metres), the
// transform and colour the robot file gives it, and the file it came from (empty when generated).
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "dsl/robot_config.h"
#include "kinematics/segment_frames.h"
#include "mesh/triangle_mesh.h"
#include "model/model.h"

namespace blaberus::mesh {

struct SegmentMesh {
  std::shared_ptr<const TriangleMesh> mesh;  // already scaled to metres, in the mesh file's frame
  Eigen::Affine3d offset = Eigen::Affine3d::Identity();  // mesh frame -> segment frame (rigid)
  std::array<float, 3> colour{0.72f, 0.72f, 0.75f};
  std::filesystem::path file;  // absolute; empty for a generated mesh
  double unit = 1.0;           // metres per file unit
};

struct RobotMeshes {
  SegmentMesh body;
  std::map<std::string, std::map<kinematics::Segment, SegmentMesh>> legs;  // leg type -> segment
  const SegmentMesh* find(const std::string& leg_type, kinematics::Segment s) const;
};

// The default colours of generated meshes: body, and per segment.
std::array<float, 3> default_colour(std::optional<kinematics::Segment> s);

// Meshes for every segment of the model: the robot file's `meshes:` entries (files resolved
// relative to the file that names them, through `sources`; key paths start with `key_prefix`,
// "robot." for robot and scenario files), generated meshes for the rest. A mesh entry for an
// unknown leg type or segment, or a file that is missing, empty or unreadable, is an InputError
// naming the file and the segment.
RobotMeshes load_robot_meshes(const dsl::RobotConfig& cfg, const model::Model& m, const dsl::SourceMap* sources = nullptr,
                              const std::string& key_prefix = "robot.");

// Generated meshes only.
RobotMeshes generated_meshes(const model::Model& m);

// The transform of a MeshOffsetConfig.
Eigen::Affine3d offset_transform(const dsl::MeshOffsetConfig& o);

}  // namespace blaberus::mesh
