#include "control/stance_forces.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace blaberus::control {
namespace {

constexpr std::size_t kMaxLegs = 8;

}  // namespace

BodyEstimate body_from_stance_feet(std::span<const Eigen::Vector3d> feet, std::span<const char> stance, const Eigen::Vector3d& com) {
  BodyEstimate b;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t i = 0; i < feet.size() && i < stance.size(); ++i)
    if (stance[i]) mean += feet[i], ++n;
  if (n < 3) return b;
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < feet.size() && i < stance.size(); ++i)
    if (stance[i]) cov += (feet[i] - mean) * (feet[i] - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // The plane needs two spread directions: feet on one line leave the normal undetermined.
  if (!(eig.eigenvalues()(1) > 1e-8 * std::max(1e-12, eig.eigenvalues()(2)))) return b;
  Eigen::Vector3d nrm = eig.eigenvectors().col(0);
  if (nrm.dot(com - mean) < 0) nrm = -nrm;
  b.valid = true;
  b.normal = nrm.normalized();
  b.height = b.normal.dot(com - mean);
  // With the body turned by R = Ry(pitch) Rx(roll) against the ground, the ground's normal seen
  // from the body is R^T z = (-sin pitch, sin roll cos pitch, cos roll cos pitch).
  b.roll = std::atan2(b.normal.y(), b.normal.z());
  b.pitch = std::atan2(-b.normal.x(), std::hypot(b.normal.y(), b.normal.z()));
  return b;
}

void distribute_forces(std::span<const Eigen::Vector3d> feet, std::span<const char> stance, const Eigen::Vector3d& com,
                       const BodyEstimate& body, const WrenchDemand& d, const DistributionSettings& s, FootForces& out) {
  out.force.resize(feet.size());
  for (auto& f : out.force) f.setZero();
  out.met = false;
  const Eigen::Vector3d n = body.normal;
  // The ground's own axes: x along the body's x projected on the ground, y completing.
  Eigen::Vector3d ex = (Eigen::Vector3d::UnitX() - n * n.x());
  if (ex.norm() < 1e-9) return;
  ex.normalize();
  const Eigen::Vector3d ey = n.cross(ex);
  // Unknowns: the normal force of each stance foot; rows: force along n, moments about ex, ey.
  std::array<std::size_t, kMaxLegs> idx{};
  std::size_t m = 0;
  for (std::size_t i = 0; i < feet.size() && i < stance.size() && m < kMaxLegs; ++i)
    if (stance[i]) idx[m++] = i;
  if (m == 0) return;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, static_cast<int>(kMaxLegs)> A(3, static_cast<int>(m));
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector3d r = feet[idx[k]] - com;
    const Eigen::Vector3d mo = r.cross(n);  // moment of a unit normal force
    A(0, static_cast<int>(k)) = 1.0;
    A(1, static_cast<int>(k)) = mo.dot(ex);
    A(2, static_cast<int>(k)) = mo.dot(ey);
  }
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, static_cast<int>(kMaxLegs), 1> f(static_cast<int>(m));
  // The normal forces for a wanted (force, moment about ex, moment about ey).
  const auto solve_normals = [&](const Eigen::Vector3d& b) {
    std::array<bool, kMaxLegs> held{};
    for (std::size_t pass = 0; pass <= m; ++pass) {
      // Held feet carry min_force; the free ones solve the rest, least norm (regularised so two
      // feet, or feet on a line, still give the force row its best share).
      Eigen::Vector3d rhs = b;
      int free_count = 0;
      for (std::size_t k = 0; k < m; ++k)
        if (held[k]) rhs -= A.col(static_cast<int>(k)) * s.min_force;
        else ++free_count;
      if (free_count == 0) break;
      Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, static_cast<int>(kMaxLegs)> Af(3, free_count);
      for (std::size_t k = 0, c = 0; k < m; ++k)
        if (!held[k]) Af.col(static_cast<int>(c++)) = A.col(static_cast<int>(k));
      Eigen::Matrix3d G = Af * Af.transpose();
      G += 1e-9 * std::max(1.0, G.trace()) * Eigen::Matrix3d::Identity();
      const Eigen::Vector3d lambda = G.ldlt().solve(rhs);
      const auto ff = (Af.transpose() * lambda).eval();
      for (std::size_t k = 0, c = 0; k < m; ++k) f(static_cast<int>(k)) = held[k] ? s.min_force : ff(static_cast<int>(c++));
      // Hold the lowest foot below the floor and solve again.
      int lowest = -1;
      for (std::size_t k = 0; k < m; ++k)
        if (!held[k] && f(static_cast<int>(k)) < s.min_force && (lowest < 0 || f(static_cast<int>(k)) < f(lowest))) lowest = static_cast<int>(k);
      if (lowest < 0) return true;
      held[static_cast<std::size_t>(lowest)] = true;
    }
    for (std::size_t k = 0; k < m; ++k) f(static_cast<int>(k)) = std::max(f(static_cast<int>(k)), s.min_force);
    return false;
  };
  // The tangential demand is shared in proportion to the normal forces; its moment about the centre
  // of mass changes what the normal forces must give, so the two are solved in turn (three rounds
  // settle it to well below a newton-metre for any stance the robot has).
  const Eigen::Vector3d wanted(d.normal_force, d.roll_moment, d.pitch_moment);
  std::array<Eigen::Vector3d, kMaxLegs> tangential{};
  bool ok = false, capped = false;
  constexpr int kRounds = 4;
  for (int round = 0; round < kRounds; ++round) {
    Eigen::Vector3d b = wanted;
    for (std::size_t k = 0; k < m; ++k) {
      const Eigen::Vector3d mo = (feet[idx[k]] - com).cross(tangential[k]);
      b(1) -= mo.dot(ex);
      b(2) -= mo.dot(ey);
    }
    ok = solve_normals(b);
    if (round == kRounds - 1) break;  // the last normals balance the tangential forces they are given
    double total = 0;
    for (std::size_t k = 0; k < m; ++k) total += f(static_cast<int>(k));
    for (std::size_t k = 0; k < m; ++k) {
      const Eigen::Vector2d t = total > 0 ? Eigen::Vector2d(d.tangential * (f(static_cast<int>(k)) / total)) : Eigen::Vector2d::Zero();
      tangential[k] = t.x() * ex + t.y() * ey;
    }
  }
  // Inside the friction cones: a share beyond mu f_n is cut (and the wrench no longer met).
  for (std::size_t k = 0; k < m; ++k) {
    const double cap = s.friction * f(static_cast<int>(k)), t = tangential[k].norm();
    if (t > cap) {
      tangential[k] *= cap / t;
      capped = true;
    }
  }
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero(), moment_sum = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < m; ++k) {
    out.force[idx[k]] = f(static_cast<int>(k)) * n + tangential[k];
    force_sum += out.force[idx[k]];
    moment_sum += (feet[idx[k]] - com).cross(out.force[idx[k]]);
  }
  const Eigen::Vector3d achieved(force_sum.dot(n), moment_sum.dot(ex), moment_sum.dot(ey));
  out.met = ok && !capped && (achieved - wanted).norm() <= 1e-6 * std::max(1.0, wanted.norm());
}

}  // namespace blaberus::control
