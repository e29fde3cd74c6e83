#include "kinematics/forward.h"

#include <cassert>
#include <cmath>

#include "common/errors.h"

namespace blaberus::kinematics {
namespace {

// Left legs: the right-side chain with mirrored angles, then the result mirrored in y.
inline double right_angle(const LegModel& leg, std::span<const double> q, int j) {
  return leg.mirror_sign[static_cast<std::size_t>(j)] * q[static_cast<std::size_t>(j)];
}

inline model::Matrix3d chain(const LegModel& leg, const std::vector<model::Rotation>& rs, std::span<const double> q) {
  model::Matrix3d r = model::Matrix3d::Identity();
  for (const auto& rot : rs) {
    const double a = rot.joint >= 0 ? right_angle(leg, q, rot.joint) + rot.angle : rot.angle;
    r = r * model::rotation(rot.axis, a);
  }
  return r;
}

// R(axis, a) v without forming R (model::rotation's convention).
inline Vector3d rotated(model::Axis axis, double a, const Vector3d& v) {
  const double c = std::cos(a), s = std::sin(a);
  switch (axis) {
    case model::Axis::X: return {v.x(), c * v.y() - s * v.z(), s * v.y() + c * v.z()};
    case model::Axis::Y: return {c * v.x() + s * v.z(), v.y(), -s * v.x() + c * v.z()};
    case model::Axis::Z: break;
  }
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

// chain(leg, rs, q) * v, the innermost rotation first: a rotation of a vector costs a sixth of a
// matrix product, and foot_position() runs for every leg twice per control tick.
inline Vector3d chain_applied(const LegModel& leg, const std::vector<model::Rotation>& rs, std::span<const double> q, Vector3d v) {
  for (auto it = rs.rbegin(); it != rs.rend(); ++it) v = rotated(it->axis, it->joint >= 0 ? right_angle(leg, q, it->joint) + it->angle : it->angle, v);
  return v;
}

void check_size(const LegModel& leg, std::span<const double> q) {
  if (static_cast<int>(q.size()) != leg.dof())
    throw InputError("leg " + leg.name + " has " + std::to_string(leg.dof()) + " joints, got " + std::to_string(q.size()) + " angles");
}

}  // namespace

LegPose forward_kinematics(const LegModel& leg, std::span<const double> q) {
  check_size(leg, q);
  const int n = leg.dof();
  model::Matrix3d r = chain(leg, leg.c01, q);
  LegPose p;
  p.bc_frame[0] = Vector3d::Zero();
  p.bc_frame[1] = r * leg.l1;
  r = r * chain(leg, leg.c12, q);
  p.bc_frame[2] = p.bc_frame[1] + r * leg.l2;
  r = r * model::rotation(model::Axis::Z, right_angle(leg, q, n - 2));
  p.bc_frame[3] = p.bc_frame[2] + r * leg.l3;
  r = r * model::rotation(model::Axis::Z, right_angle(leg, q, n - 1));
  p.bc_frame[4] = p.bc_frame[3] + r * leg.tibia_to_foot();
  for (int i = 0; i < LegPose::kPoints; ++i) {
    if (leg.side == model::Side::Left) p.bc_frame[i].y() = -p.bc_frame[i].y();
    p.body_frame[i] = leg.attachment + p.bc_frame[i];
  }
  return p;
}

Vector3d foot_position(const LegModel& leg, std::span<const double> q) {
  assert(static_cast<int>(q.size()) == leg.dof());
  const int n = leg.dof();
  // Innermost first: p = C01 (l1 + C12 (l2 + Rz(cf) (l3 + Rz(ft) (l4 + l5)))), l5 the tarsus.
  Vector3d v = rotated(model::Axis::Z, right_angle(leg, q, n - 1), leg.tibia_to_foot()) + leg.l3;
  v = rotated(model::Axis::Z, right_angle(leg, q, n - 2), v) + leg.l2;
  v = chain_applied(leg, leg.c12, q, v) + leg.l1;
  v = chain_applied(leg, leg.c01, q, v);
  if (leg.side == model::Side::Left) v.y() = -v.y();
  return v;
}

}  // namespace blaberus::kinematics
