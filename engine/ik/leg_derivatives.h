#pragma once
// Foot position of one leg with its exact first and second derivatives in the joint angles,
// as the Modified Moore-Penrose solver needs them (the Gamma term of equation 14 is built from
// the second derivatives).
#include <Eigen/Core>
#include <array>
#include <span>

#include "model/model.h"

namespace blaberus::ik {

inline constexpr int kMaxLegDof = 5;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLegDof, 1>;
using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLegDof, kMaxLegDof>;
using LegJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegDof>;

inline std::span<const double> as_span(const JointVector& q) { return {q.data(), static_cast<std::size_t>(q.size())}; }

struct FootDerivatives {
  Eigen::Vector3d p;                 // foot in the BC frame [m]
  LegJacobian J;                     // dp/dq [m/rad]
  std::array<JointMatrix, 3> H;      // H[k](i, l) = d2 p_k / dq_i dq_l [m/rad^2]
};

// Every joint of a leg is a revolute axis of the chain, so the derivatives follow from the axes:
// column i of J is w_i x (p - o_i), and d2p/dq_i dq_l = w_a x J_b with a the more proximal joint
// of the two and b the more distal one. Exact, no finite differences.
// `with_second`: false skips H (the rear leg and Newton steps do not need it).
void foot_derivatives(const model::LegModel& leg, std::span<const double> q, FootDerivatives& out,
                      bool with_second = true);

}  // namespace blaberus::ik
