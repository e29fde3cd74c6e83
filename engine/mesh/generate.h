#pragma once
// Parametric meshes of Robot V built from the robot file's geometry: the body's exoskeleton
// frame and each leg segment, in its segment frame (kinematics/segment_frames.h), metres.
// They are what the renderer draws for a segment without a mesh file, and what
// `blaberus meshes generate` writes to meshes/.
#include <filesystem>
#include <string>
#include <vector>

#include "kinematics/segment_frames.h"
#include "mesh/mesh_io.h"
#include "mesh/triangle_mesh.h"
#include "model/model.h"

namespace blaberus::mesh {

// Tube radii of the generated segments [m] (Robot V's aluminium tubes are about 3/4 in).
struct GeneratedSizes {
  double coxa_radius = 0.0254 * 0.40;
  double femur_radius = 0.0254 * 0.36;
  double tibia_radius = 0.0254 * 0.28;
  double joint_radius = 0.0254 * 0.50;   // the knuckle drawn along each joint axis
  double foot_radius = 0.0254 * 0.40;
  double rail = 0.0254 * 0.75;           // body frame rails: square section side
};

// The segment of a leg type, right side, in its own frame. Empty if the leg has no such segment.
TriangleMesh generate_segment(const model::LegModel& leg, kinematics::Segment s, const GeneratedSizes& z = {});

// The body frame: two side rails over the body length at the BC joints' |y|, cross members at
// each leg row and at both ends, a mounting block under each BC joint.
TriangleMesh generate_body(const model::Model& m, const GeneratedSizes& z = {});

// The right-side leg of each type (front, middle, rear), in canonical order.
std::vector<const model::LegModel*> leg_types(const model::Model& m);

struct GeneratedFile {
  std::string key;  // "body", "front.coxa_I", ...
  std::filesystem::path file;
};

// Writes body<ext> and <type>_<segment><ext> into `dir` (created), vertices in units of `unit`
// metres. Returns what it wrote, in order.
std::vector<GeneratedFile> write_generated_meshes(const model::Model& m, const std::filesystem::path& dir, MeshFormat format,
                                                  double unit);

}  // namespace blaberus::mesh
