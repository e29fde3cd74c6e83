#include "mesh/generate.h"

#include <algorithm>
#include <cmath>

namespace blaberus::mesh {
namespace {

using kinematics::Segment;

// The axis of the joint at the segment's proximal end, in the segment frame.
Eigen::Vector3d proximal_joint_axis(const model::LegModel& leg, Segment s) {
  auto last_joint_axis = [](const std::vector<model::Rotation>& rs, Eigen::Vector3d fallback) {
    for (auto it = rs.rbegin(); it != rs.rend(); ++it)
      if (it->joint >= 0) return Eigen::Vector3d(Eigen::Vector3d::Unit(static_cast<int>(it->axis)));
    return fallback;
  };
  switch (s) {
    case Segment::GammaLink: return Eigen::Vector3d::UnitZ();
    case Segment::CoxaI: return last_joint_axis(leg.c01, Eigen::Vector3d::UnitY());
    case Segment::CoxaII: return last_joint_axis(leg.c12, Eigen::Vector3d::Zero());
    case Segment::Femur:
    case Segment::Tibia: return Eigen::Vector3d::UnitZ();
    case Segment::Tarsus:  // rigid with the tibia: no joint to draw
    case Segment::Foot: break;
  }
  return Eigen::Vector3d::Zero();
}

TriangleMesh knuckle(const Eigen::Vector3d& axis, double radius) {
  return cylinder(-0.6 * radius * axis, 0.6 * radius * axis, radius);
}

}  // namespace

TriangleMesh generate_segment(const model::LegModel& leg, Segment s, const GeneratedSizes& z) {
  TriangleMesh m;
  if (!kinematics::has_segment(leg, s)) return m;
  auto tube = [&](const Eigen::Vector3d& l, double r) {
    m.append(cylinder(Eigen::Vector3d::Zero(), l, r));
    const Eigen::Vector3d axis = proximal_joint_axis(leg, s);
    if (axis.squaredNorm() > 0) m.append(knuckle(axis, z.joint_radius));
  };
  switch (s) {
    case Segment::GammaLink: {
      // A yoke around the gamma axis carrying the beta bearing.
      m.append(cylinder(Eigen::Vector3d(0, 0, -0.7 * z.joint_radius), Eigen::Vector3d(0, 0, 0.7 * z.joint_radius), 1.1 * z.joint_radius));
      break;
    }
    case Segment::CoxaI: tube(leg.l1, z.coxa_radius); break;
    case Segment::CoxaII: tube(leg.l2, z.coxa_radius); break;
    case Segment::Femur: tube(leg.l3, z.femur_radius); break;
    case Segment::Tibia: tube(leg.l4, z.tibia_radius); break;
    case Segment::Tarsus: tube(leg.l5, 0.8 * z.tibia_radius); break;
    case Segment::Foot: m.append(sphere(z.foot_radius)); break;
  }
  return m;
}

std::vector<const model::LegModel*> leg_types(const model::Model& m) {
  std::vector<const model::LegModel*> out;
  for (const auto& leg : m.legs) {
    if (leg.side != model::Side::Right) continue;
    bool seen = false;
    for (const auto* l : out) seen = seen || l->type == leg.type;
    if (!seen) out.push_back(&leg);
  }
  return out;
}

TriangleMesh generate_body(const model::Model& m, const GeneratedSizes& z) {
  TriangleMesh out;
  double half_width = 0.0, x_min = 0.0, x_max = 0.0;
  for (const auto& leg : m.legs) {
    half_width = std::max(half_width, std::abs(leg.attachment.y()));
    x_min = std::min(x_min, leg.attachment.x());
    x_max = std::max(x_max, leg.attachment.x());
  }
  const double half_len = std::max({0.5 * m.body_length, x_max + z.rail, -x_min + z.rail});
  const double r = 0.5 * z.rail;
  // The rails run just inside the BC joints so the joint knuckles stay visible.
  const double y_rail = std::max(half_width - z.joint_radius - r, r);
  for (double side : {-1.0, 1.0}) {
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.translation() = Eigen::Vector3d(0, side * y_rail, 0);
    out.append(box(Eigen::Vector3d(half_len, r, r)), t);
  }
  std::vector<double> rows{-half_len + r, half_len - r};
  for (const auto& leg : m.legs) rows.push_back(leg.attachment.x());
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), rows.end());
  // Cross members reach into the rails and are a little thinner than them, so no face of one
  // lies on a face of another: the frame is a set of closed solids that overlap (a mesh whose
  // pieces touch face to face is not a 2-manifold, and its coplanar faces render striped).
  for (double x : rows) {
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.translation() = Eigen::Vector3d(x, 0, 0);
    out.append(box(Eigen::Vector3d(0.9 * r, y_rail, 0.9 * r)), t);
  }
  // A block from the rail out to each BC joint, below the joint so the gamma yoke sits on it.
  for (const auto& leg : m.legs) {
    const double side = leg.attachment.y() < 0 ? -1.0 : 1.0;
    const double y0 = side * y_rail, y1 = leg.attachment.y();
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.translation() = Eigen::Vector3d(leg.attachment.x(), 0.5 * (y0 + y1), leg.attachment.z() - z.joint_radius - r);
    out.append(box(Eigen::Vector3d(1.2 * r, 0.5 * std::abs(y1 - y0) + r, r)), t);
  }
  return out;
}

std::vector<GeneratedFile> write_generated_meshes(const model::Model& m, const std::filesystem::path& dir, MeshFormat format,
                                                  double unit) {
  std::filesystem::create_directories(dir);
  std::vector<GeneratedFile> out;
  const std::string ext = mesh_extension(format);
  const auto body = dir / ("body" + ext);
  save_mesh(generate_body(m), body, format, unit);
  out.push_back({"body", body});
  for (const auto* leg : leg_types(m)) {
    for (auto s : kinematics::kSegments) {
      if (!kinematics::has_segment(*leg, s)) continue;
      const auto f = dir / (leg->type + "_" + kinematics::segment_name(s) + ext);
      save_mesh(generate_segment(*leg, s), f, format, unit);
      out.push_back({leg->type + "." + kinematics::segment_name(s), f});
    }
  }
  return out;
}

}  // namespace blaberus::mesh
