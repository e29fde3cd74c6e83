#include "kinematics/segment_frames.h"

#include "common/errors.h"

namespace blaberus::kinematics {
namespace {

constexpr std::array<const char*, 7> kNames{"gamma_link", "coxa_I", "coxa_II", "femur", "tibia", "tarsus", "foot"};

double right_angle(const model::LegModel& leg, std::span<const double> q, int j) {
  return leg.mirror_sign[static_cast<std::size_t>(j)] * q[static_cast<std::size_t>(j)];
}

double rotation_angle(const model::LegModel& leg, const model::Rotation& r, std::span<const double> q) {
  return r.joint >= 0 ? right_angle(leg, q, r.joint) + r.angle : r.angle;
}

int joint_rotations(const std::vector<model::Rotation>& rs) {
  int n = 0;
  for (const auto& r : rs) n += r.joint >= 0 ? 1 : 0;
  return n;
}

}  // namespace

const char* segment_name(Segment s) { return kNames[static_cast<std::size_t>(s)]; }

bool parse_segment(const std::string& name, Segment& out) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) {
      out = kSegments[i];
      return true;
    }
  return false;
}

std::string segment_names() {
  std::string s;
  for (const char* n : kNames) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

bool has_segment(const model::LegModel& leg, Segment s) {
  if (s == Segment::GammaLink) return joint_rotations(leg.c01) >= 2;
  if (s == Segment::Tarsus) return leg.has_tarsus();
  return true;
}

Eigen::Matrix3d side_mirror(const model::LegModel& leg) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  if (leg.side == model::Side::Left) m(1, 1) = -1.0;
  return m;
}

std::vector<SegmentFrame> segment_frames(const model::LegModel& leg, std::span<const double> q) {
  if (static_cast<int>(q.size()) != leg.dof())
    throw InputError("leg " + leg.name + " has " + std::to_string(leg.dof()) + " joints, got " + std::to_string(q.size()) + " angles");
  const Eigen::Matrix3d mirror = side_mirror(leg);
  std::vector<SegmentFrame> out;
  auto add = [&](Segment s, const Eigen::Matrix3d& r, const Eigen::Vector3d& origin) {
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.linear() = mirror * r;
    t.translation() = leg.attachment + mirror * origin;
    out.push_back({s, t});
  };
  const int n = leg.dof();
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  bool gamma_done = !has_segment(leg, Segment::GammaLink);
  for (const auto& rot : leg.c01) {
    r = r * model::rotation(rot.axis, rotation_angle(leg, rot, q));
    if (!gamma_done && rot.joint >= 0) {
      add(Segment::GammaLink, r, Eigen::Vector3d::Zero());
      gamma_done = true;
    }
  }
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  add(Segment::CoxaI, r, p);
  p += r * leg.l1;
  for (const auto& rot : leg.c12) r = r * model::rotation(rot.axis, rotation_angle(leg, rot, q));
  add(Segment::CoxaII, r, p);
  p += r * leg.l2;
  r = r * model::rotation(model::Axis::Z, right_angle(leg, q, n - 2));
  add(Segment::Femur, r, p);
  p += r * leg.l3;
  r = r * model::rotation(model::Axis::Z, right_angle(leg, q, n - 1));
  add(Segment::Tibia, r, p);
  p += r * leg.l4;
  if (leg.has_tarsus()) {
    add(Segment::Tarsus, r, p);
    p += r * leg.l5;
  }
  add(Segment::Foot, r, p);
  return out;
}

}  // namespace blaberus::kinematics
