#pragma once
// Inverse kinematics of one leg by the Modified Moore-Penrose method (seed section 3.2.1,
// equations 8-18; Mussa-Ivaldi and Hogan's integrable pseudoinverse): among the joint angles
// that put the foot on the target, the one that minimises the strain energy of springs of
// stiffness K_j holding each joint at the middle of its range.
#include <Eigen/Core>
#include <span>
#include <string_view>
#include <vector>

#include "ik/leg_derivatives.h"

namespace blaberus::ik {

enum class IkStatus {
  Ok,           // on target, every joint inside the ROM
  OutOfRom,     // on target, but at least one joint outside its ROM (worst_joint, rom_excess)
  Singular,     // the Jacobian lost rank at or on the way to the target; q is the closest point found
  Unreachable,  // no pose inside the ROM reaches the target; q is the closest pose inside the ROM
};
std::string_view status_name(IkStatus s);

struct MmpOptions {
  // Diagonal joint stiffness K_j [1/rad^2 relative]; empty: 1 / range_i^2 of the active ROM.
  std::vector<double> stiffness;
  int steps = 20;                         // integration steps along the straight path from mid-range
  double tolerance = 1e-6 * 0.0254;       // |FK(q) - target| [m] a solution must meet
  int max_newton = 30;                    // Newton iterations of the final polish
  double singular_ratio = 1e-3;           // sigma_min / sigma_max of J below this: singular (about 1 mrad from a stretched pose)
};

struct IkResult {
  IkStatus status = IkStatus::Unreachable;
  JointVector q;                          // [rad], engine convention, the leg's joint order
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();   // FK(q) [m], BC frame
  double error = 0.0;                     // |foot - target| [m]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // foot force F of equation 18 at q
  int worst_joint = -1;                   // joint furthest outside its ROM, or -1
  double rom_excess = 0.0;                // how far outside [rad]
  int iterations = 0;                     // integration steps + Newton iterations used
  bool ok() const { return status == IkStatus::Ok; }
  bool on_target() const { return status == IkStatus::Ok || status == IkStatus::OutOfRom; }
};

// The stiffness the solver uses for a leg: `opts.stiffness` if given (size must equal dof), else
// 1 / range^2 per joint. InputError on a wrong size or a non-positive value.
JointVector joint_stiffness(const model::LegModel& leg, const MmpOptions& opts);
JointVector mid_range(const model::LegModel& leg);

// Integrates from the mid-range pose along the straight line to the target in `steps` steps,
// then polishes with Newton's method on the optimality conditions (equations 9 and 10).
// Legs with three joints are not redundant: they are solved exactly (Newton on FK alone).
IkResult solve_ik_mmp(const model::LegModel& leg, const Eigen::Vector3d& target, const MmpOptions& opts = {});

// Warm start from a previous solution (a neighbouring target along a path): a short
// integration from `q_start`, then the same polish. Falls back to the cold solve if it fails.
IkResult solve_ik_mmp_from(const model::LegModel& leg, const Eigen::Vector3d& target, std::span<const double> q_start,
                           const MmpOptions& opts = {});

// How far q is outside the leg's ROM: the worst joint and its excess (0 if inside).
std::pair<int, double> rom_violation(const model::LegModel& leg, std::span<const double> q);

}  // namespace blaberus::ik
