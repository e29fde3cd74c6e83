#include "mesh/robot_meshes.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "common/errors.h"
#include "mesh/generate.h"
#include "mesh/mesh_io.h"

namespace blaberus::mesh {
namespace {

using kinematics::Segment;

SourceLoc where(const dsl::SourceMap* sources, const std::string& key) {
  if (sources)
    if (auto it = sources->find(key); it != sources->end()) return it->second;
  return {};
}

SegmentMesh load_entry(const dsl::MeshConfig& c, const dsl::SourceMap* sources, const std::string& key, const std::string& what) {
  const SourceLoc loc = where(sources, key + ".file");
  if (c.file.empty()) throw InputError(loc, key + ".file", "no mesh file given for " + what);
  std::filesystem::path f = c.file;
  // Relative to the file that wrote the name, so a robot file and its meshes move together.
  if (f.is_relative() && !loc.file.empty()) f = std::filesystem::path(loc.file).parent_path() / f;
  f = std::filesystem::absolute(f).lexically_normal();
  SegmentMesh s;
  try {
    s.mesh = std::make_shared<const TriangleMesh>(load_mesh(f, c.unit.si, what));
  } catch (const InputError& e) {
    // Point at the robot file's key as well as the mesh file.
    auto d = e.diagnostics();
    if (!d.empty() && loc.line > 0) {
      d.front().hint = "named at " + loc.str() + " (" + key + ".file)" + (d.front().hint.empty() ? "" : "; " + d.front().hint);
    }
    throw InputError(std::move(d));
  }
  s.offset = offset_transform(c.offset);
  for (int i = 0; i < 3; ++i) s.colour[static_cast<std::size_t>(i)] = static_cast<float>(c.colour[static_cast<std::size_t>(i)]);
  s.file = f;
  s.unit = c.unit.si;
  return s;
}

SegmentMesh generated(TriangleMesh m, std::optional<Segment> s) {
  SegmentMesh out;
  out.mesh = std::make_shared<const TriangleMesh>(std::move(m));
  out.colour = default_colour(s);
  return out;
}

}  // namespace

std::array<float, 3> default_colour(std::optional<Segment> s) {
  if (!s) return {0.35f, 0.37f, 0.42f};  // body frame: dark anodised
  switch (*s) {
    case Segment::GammaLink: return {0.30f, 0.32f, 0.36f};
    case Segment::CoxaI: return {0.80f, 0.52f, 0.20f};
    case Segment::CoxaII: return {0.85f, 0.62f, 0.25f};
    case Segment::Femur: return {0.25f, 0.50f, 0.78f};
    case Segment::Tibia: return {0.35f, 0.65f, 0.40f};
    case Segment::Tarsus: return {0.55f, 0.40f, 0.30f};
    case Segment::Foot: return {0.15f, 0.15f, 0.15f};
  }
  return {0.7f, 0.7f, 0.7f};
}

const SegmentMesh* RobotMeshes::find(const std::string& leg_type, Segment s) const {
  auto it = legs.find(leg_type);
  if (it == legs.end()) return nullptr;
  auto jt = it->second.find(s);
  return jt == it->second.end() ? nullptr : &jt->second;
}

Eigen::Affine3d offset_transform(const dsl::MeshOffsetConfig& o) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translation() = Eigen::Vector3d(o.translation[0].si, o.translation[1].si, o.translation[2].si);
  t.linear() = (Eigen::AngleAxisd(o.rotation[2].si, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(o.rotation[1].si, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(o.rotation[0].si, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

namespace {

// "" when the mesh reaches its segment's far joint, else how far off it is. A mesh of a segment
// (drawn in the segment frame, which starts at the proximal joint) must have material near the
// distal joint, where the next segment hangs: a mesh made for another coxa, femur or tibia does not.
std::string misfit(const SegmentMesh& sm, const model::LegModel& leg, Segment s) {
  Eigen::Vector3d end;
  switch (s) {
    case Segment::CoxaI: end = leg.l1; break;
    case Segment::CoxaII: end = leg.l2; break;
    case Segment::Femur: end = leg.l3; break;
    case Segment::Tibia: end = leg.l4; break;
    case Segment::Tarsus: end = leg.l5; break;
    default: return {};  // the gamma link and the foot end where they start
  }
  const double nearest = distance_to(*sm.mesh, sm.offset.inverse() * end);  // the offset is rigid
  const double tolerance = std::max(0.5 * 0.0254, 0.2 * end.norm());
  if (nearest <= tolerance) return {};
  return fmt::format("the segment's far joint ({:.2f}, {:.2f}, {:.2f}) in is {:.2f} in from the mesh (at most {:.2f} in)",
                     end.x() / 0.0254, end.y() / 0.0254, end.z() / 0.0254, nearest / 0.0254, tolerance / 0.0254);
}

}  // namespace

RobotMeshes generated_meshes(const model::Model& m) {
  RobotMeshes out;
  out.body = generated(generate_body(m), std::nullopt);
  for (const auto* leg : leg_types(m))
    for (auto s : kinematics::kSegments)
      if (kinematics::has_segment(*leg, s)) out.legs[leg->type][s] = generated(generate_segment(*leg, s), s);
  return out;
}

RobotMeshes load_robot_meshes(const dsl::RobotConfig& cfg, const model::Model& m, const dsl::SourceMap* sources,
                              const std::string& key_prefix) {
  RobotMeshes out = generated_meshes(m);
  const std::string base = key_prefix + "meshes";
  if (cfg.meshes.body) out.body = load_entry(*cfg.meshes.body, sources, base + ".body", "segment body");
  std::vector<Diagnostic> diags;
  for (const auto& [type, segs] : cfg.meshes.legs) {
    const std::string tkey = base + ".legs." + type;
    const model::LegModel* leg = nullptr;
    for (const auto* l : leg_types(m))
      if (l->type == type) leg = l;
    if (!leg) {
      std::string types;
      for (const auto* l : leg_types(m)) types += (types.empty() ? "" : ", ") + l->type;
      diags.push_back({where(sources, tkey), tkey, "the robot has no leg type '" + type + "'", "its leg types: " + types});
      continue;
    }
    for (const auto& [name, entry] : segs) {
      const std::string key = tkey + "." + name;
      Segment s{};
      if (!kinematics::parse_segment(name, s)) {
        diags.push_back({where(sources, key), key, "unknown segment '" + name + "'", "segments are " + kinematics::segment_names()});
        continue;
      }
      if (!kinematics::has_segment(*leg, s)) {
        diags.push_back({where(sources, key), key, "the " + type + " leg has no " + name + " (its C01 has one joint)", ""});
        continue;
      }
      out.legs[type][s] = load_entry(entry, sources, key, "segment " + type + "." + name);
      if (auto problem = misfit(out.legs[type][s], *leg, s); !problem.empty())
        diags.push_back({where(sources, key + ".file"), key,
                         "the mesh " + out.legs[type][s].file.filename().string() + " does not fit this robot's " + name + ": " + problem,
                         "a mesh made for another geometry: give this robot its own (blaberus meshes generate --robot ROBOT -o DIR), or write `" +
                             name + ": null` to draw the generated one"});
    }
  }
  if (!diags.empty()) throw InputError(std::move(diags));
  return out;
}

}  // namespace blaberus::mesh
