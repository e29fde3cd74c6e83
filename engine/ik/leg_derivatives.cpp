#include "ik/leg_derivatives.h"

#include <Eigen/Geometry>

namespace blaberus::ik {
namespace {

Eigen::Vector3d unit(model::Axis a) {
  switch (a) {
    case model::Axis::X: return Eigen::Vector3d::UnitX();
    case model::Axis::Y: return Eigen::Vector3d::UnitY();
    case model::Axis::Z: return Eigen::Vector3d::UnitZ();
  }
  return Eigen::Vector3d::UnitZ();
}

// Walks the right-side chain once, recording each joint's axis and a point on it.
struct ChainWalk {
  const model::LegModel& leg;
  std::span<const double> q;
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kMaxLegDof> axis{};
  std::array<Eigen::Vector3d, kMaxLegDof> origin{};
  std::array<int, kMaxLegDof> order{};  // chain position of each joint
  int seen = 0;

  void rotate(model::Axis a, int joint, double offset) {
    double angle = offset;
    if (joint >= 0) {
      const auto j = static_cast<std::size_t>(joint);
      angle += leg.mirror_sign[j] * q[j];
      axis[j] = r * unit(a);
      origin[j] = point;
      order[j] = seen++;
    }
    r = r * model::rotation(a, angle);
  }
  void rotations(const std::vector<model::Rotation>& rs) {
    for (const auto& rot : rs) rotate(rot.axis, rot.joint, rot.angle);
  }
  void translate(const Eigen::Vector3d& l) { point += r * l; }
};

}  // namespace

void foot_derivatives(const model::LegModel& leg, std::span<const double> q, FootDerivatives& out, bool with_second) {
  const int n = leg.dof();
  ChainWalk w{leg, q};
  w.rotations(leg.c01);
  w.translate(leg.l1);
  w.rotations(leg.c12);
  w.translate(leg.l2);
  w.rotate(model::Axis::Z, n - 2, 0.0);
  w.translate(leg.l3);
  w.rotate(model::Axis::Z, n - 1, 0.0);
  w.translate(leg.tibia_to_foot());

  // Left legs: the chain runs with mirrored angles (d angle / dq = mirror_sign) and the result
  // is mirrored in y; both are applied to the axes here, so J and H come out in the leg's frame.
  const double ys = leg.side == model::Side::Left ? -1.0 : 1.0;
  const Eigen::Vector3d flip(1.0, ys, 1.0);
  out.p = w.point.cwiseProduct(flip);
  out.J.resize(3, n);
  std::array<Eigen::Vector3d, kMaxLegDof> axis_leg{};
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    // Mirroring a rotation axis through the xz plane is the axial-vector rule: w' = -M w.
    axis_leg[u] = ys * leg.mirror_sign[u] * w.axis[u].cwiseProduct(flip);
    out.J.col(i) = axis_leg[u].cross(out.p - w.origin[u].cwiseProduct(flip));
  }
  if (!with_second) return;
  for (auto& h : out.H) h.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int l = i; l < n; ++l) {
      const auto ui = static_cast<std::size_t>(i), ul = static_cast<std::size_t>(l);
      const bool i_proximal = w.order[ui] <= w.order[ul];
      const Eigen::Vector3d d = i_proximal ? axis_leg[ui].cross(out.J.col(l)) : axis_leg[ul].cross(out.J.col(i));
      for (int k = 0; k < 3; ++k) {
        out.H[static_cast<std::size_t>(k)](i, l) = d(k);
        out.H[static_cast<std::size_t>(k)](l, i) = d(k);
      }
    }
}

}  // namespace blaberus::ik
