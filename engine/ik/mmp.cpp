#include "ik/mmp.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "kinematics/forward.h"

namespace blaberus::ik {

std::string_view status_name(IkStatus s) {
  switch (s) {
    case IkStatus::Ok: return "ok";
    case IkStatus::OutOfRom: return "out_of_rom";
    case IkStatus::Singular: return "singular";
    case IkStatus::Unreachable: return "unreachable";
  }
  return "?";
}

JointVector mid_range(const model::LegModel& leg) {
  JointVector q(leg.dof());
  for (int i = 0; i < leg.dof(); ++i) q(i) = leg.rom[static_cast<std::size_t>(i)].mid();
  return q;
}

JointVector joint_stiffness(const model::LegModel& leg, const MmpOptions& opts) {
  const int n = leg.dof();
  JointVector k(n);
  if (!opts.stiffness.empty()) {
    if (static_cast<int>(opts.stiffness.size()) != n)
      throw InputError("leg " + leg.name + " has " + std::to_string(n) + " joints but " +
                       std::to_string(opts.stiffness.size()) + " joint stiffnesses were given");
    for (int i = 0; i < n; ++i) {
      k(i) = opts.stiffness[static_cast<std::size_t>(i)];
      if (!(k(i) > 0.0) || !std::isfinite(k(i)))
        throw InputError("leg " + leg.name + ": stiffness of joint " + leg.joints[static_cast<std::size_t>(i)] + " must be positive");
    }
    return k;
  }
  for (int i = 0; i < n; ++i) {
    const auto& r = leg.rom[static_cast<std::size_t>(i)];
    const double range = std::max(r.max - r.min, 1e-3);  // a locked joint: very stiff, not infinite
    k(i) = 1.0 / (range * range);
  }
  return k;
}

std::pair<int, double> rom_violation(const model::LegModel& leg, std::span<const double> q) {
  int worst = -1;
  double excess = 0.0;
  for (int i = 0; i < leg.dof(); ++i) {
    const auto& r = leg.rom[static_cast<std::size_t>(i)];
    const double qi = q[static_cast<std::size_t>(i)];
    const double e = std::max(r.min - qi, qi - r.max);
    if (e > excess + 1e-12) {
      excess = e;
      worst = i;
    }
  }
  return {worst, excess};
}

namespace {

using Eigen::Vector3d;
using KktMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLegDof + 3, kMaxLegDof + 3>;
using KktVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLegDof + 3, 1>;

constexpr double kMaxJointStep = 0.5;  // [rad] per integration step; beyond it the step is not trusted
constexpr double kMinRcond = 1e-12;

class Solver {
 public:
  Solver(const model::LegModel& leg, const MmpOptions& opts)
      : leg_(leg), opts_(opts), n_(leg.dof()), k_(joint_stiffness(leg, opts)), mid_(mid_range(leg)) {}

  IkResult cold(const Vector3d& target) {
    JointVector q = mid_;
    Vector3d f = Vector3d::Zero();  // equation 18 at mid-range: no spring is strained
    int iters = 0;
    integrate(q, f, foot(q), target, opts_.steps, iters);
    return finish(q, f, target, iters);
  }

  IkResult warm(const Vector3d& target, const JointVector& q_start) {
    JointVector q = q_start;
    Vector3d f = equilibrium_force(q);
    const Vector3d p = foot(q);
    const int steps = std::clamp(static_cast<int>(std::ceil((target - p).norm() / (0.5 * 0.0254))), 1, opts_.steps);
    int iters = 0;
    integrate(q, f, p, target, steps, iters);
    IkResult r = finish(q, f, target, iters, /*fallback=*/false);
    if (r.on_target()) return r;
    IkResult c = cold(target);
    c.iterations += r.iterations;
    return c;
  }

 private:
  Vector3d foot(const JointVector& q) const { return kinematics::foot_position(leg_, {q.data(), static_cast<std::size_t>(n_)}); }
  void derive(const JointVector& q, bool second) { foot_derivatives(leg_, {q.data(), static_cast<std::size_t>(n_)}, d_, second); }
  bool redundant() const { return n_ > 3; }

  // K_j - Gamma, Gamma_il = sum_k d2p_k/dq_i dq_l F_k (equations 13-15).
  JointMatrix stiffness_minus_gamma(const Vector3d& f) const {
    JointMatrix a = k_.asDiagonal();
    for (int k = 0; k < 3; ++k) a -= d_.H[static_cast<std::size_t>(k)] * f(k);
    return a;
  }

  // Equation 18: F = (J J^T)^-1 J K (q - q_mid).
  Vector3d equilibrium_force(const JointVector& q) {
    derive(q, false);
    return force_from_current_derivatives(q);
  }
  // The same with d_ already derived at q.
  Vector3d force_from_current_derivatives(const JointVector& q) const {
    const Eigen::Matrix3d jjt = d_.J * d_.J.transpose();
    return jjt.ldlt().solve(d_.J * (k_.cwiseProduct(q - mid_)));
  }

  // Equations 16 and 17 along the straight path; each step aims at the next path point from the
  // current foot position, so integration drift does not accumulate.
  void integrate(JointVector& q, Vector3d& f, const Vector3d& from, const Vector3d& target, int steps, int& iters) {
    for (int s = 1; s <= steps; ++s) {
      const Vector3d goal = from + (target - from) * (static_cast<double>(s) / steps);
      ++iters;
      if (!(redundant() ? mmp_step(q, f, goal) : exact_step(q, goal))) return;
    }
  }

  bool mmp_step(JointVector& q, Vector3d& f, const Vector3d& goal) {
    derive(q, true);
    const Eigen::PartialPivLU<JointMatrix> a(stiffness_minus_gamma(f));
    if (!(a.rcond() > kMinRcond)) return false;
    const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxLegDof, 3> x = a.solve(d_.J.transpose());  // (K-G)^-1 J^T
    const Eigen::Matrix3d s = d_.J * x;                                                               // J (K-G)^-1 J^T
    const Eigen::PartialPivLU<Eigen::Matrix3d> slu(s);
    if (!(slu.rcond() > kMinRcond)) return false;
    const Vector3d lambda = slu.solve(goal - d_.p);
    const JointVector dq = x * lambda;  // J* dp
    if (!dq.allFinite() || dq.norm() > kMaxJointStep) return false;
    q += dq;
    f += lambda;
    return true;
  }

  bool exact_step(JointVector& q, const Vector3d& goal) {
    derive(q, false);
    const Eigen::Matrix3d j = d_.J;
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(j);
    if (!(lu.rcond() > kMinRcond)) return false;
    const JointVector dq = lu.solve(goal - d_.p);
    if (!dq.allFinite() || dq.norm() > kMaxJointStep) return false;
    q += dq;
    return true;
  }

  // Newton's method on the optimality conditions K dq - J^T F = 0 (eq. 9), FK(q) = target (eq. 10).
  bool polish(JointVector& q, Vector3d& f, const Vector3d& target, int& iters) {
    for (int it = 0; it < opts_.max_newton; ++it) {
      derive(q, redundant());
      const Vector3d rp = d_.p - target;
      if (!redundant()) {
        if (rp.norm() < opts_.tolerance) return true;
        ++iters;
        if (!exact_step(q, target)) return false;
        continue;
      }
      const JointVector kdq = k_.cwiseProduct(q - mid_);
      const JointVector rq = kdq - d_.J.transpose() * f;
      if (rp.norm() < opts_.tolerance && rq.norm() <= 1e-9 * (1.0 + kdq.norm())) return true;
      ++iters;
      KktMatrix m = KktMatrix::Zero(n_ + 3, n_ + 3);
      m.topLeftCorner(n_, n_) = stiffness_minus_gamma(f);
      m.topRightCorner(n_, 3) = -d_.J.transpose();
      m.bottomLeftCorner(3, n_) = d_.J;
      KktVector rhs(n_ + 3);
      rhs << -rq, -rp;
      const Eigen::PartialPivLU<KktMatrix> lu(m);
      if (!(lu.rcond() > kMinRcond)) return false;
      const KktVector step = lu.solve(rhs);
      if (!step.allFinite() || step.head(n_).norm() > kMaxJointStep) return false;
      q += step.head(n_);
      f += step.tail(3);
    }
    derive(q, false);
    return (d_.p - target).norm() < opts_.tolerance;
  }

  // Damped least squares inside the ROM box: the closest pose to the target the joints allow.
  JointVector closest_in_rom(JointVector q, const Vector3d& target, int& iters) {
    auto clamp = [&](JointVector& v) {
      for (int i = 0; i < n_; ++i) v(i) = std::clamp(v(i), leg_.rom[static_cast<std::size_t>(i)].min, leg_.rom[static_cast<std::size_t>(i)].max);
    };
    clamp(q);
    double lambda = 1e-4;
    double err = (foot(q) - target).norm();
    for (int it = 0; it < 200 && err >= opts_.tolerance; ++it) {
      ++iters;
      derive(q, false);
      const JointMatrix jtj = d_.J.transpose() * d_.J;
      const double scale = std::max(jtj.diagonal().maxCoeff(), 1e-12);
      JointMatrix damped = jtj;
      damped.diagonal().array() += lambda * scale;
      JointVector next = q + damped.ldlt().solve(d_.J.transpose() * (target - d_.p));
      clamp(next);
      const double next_err = (foot(next) - target).norm();
      if (next.allFinite() && next_err < err) {
        const bool stalled = (next - q).norm() < 1e-12;
        q = next;
        err = next_err;
        lambda = std::max(lambda / 3.0, 1e-9);
        if (stalled) break;
      } else {
        lambda *= 4.0;
        if (lambda > 1e6) break;
      }
    }
    return q;
  }

  IkResult finish(JointVector q, Vector3d f, const Vector3d& target, int iters, bool fallback = true) {
    IkResult r;
    bool on_target = q.allFinite() && polish(q, f, target, iters);
    if (!on_target) {
      r.iterations = iters;
      if (!fallback) return r;
      // The straight path left the workspace or met a singular system. Search inside the ROM
      // (from the better of mid-range and the last iterate) and, if that reaches the target,
      // polish there: the solution is then a local optimum rather than the path's.
      const JointVector start = q.allFinite() && (foot(q) - target).norm() < (foot(mid_) - target).norm() ? q : mid_;
      q = closest_in_rom(start, target, iters);
      JointVector q2 = q;
      f = equilibrium_force(q2);
      on_target = (foot(q) - target).norm() < 1e3 * opts_.tolerance && polish(q2, f, target, iters);
      if (on_target) q = q2;
      else r.status = (foot(q) - target).norm() < opts_.tolerance ? IkStatus::Singular : IkStatus::Unreachable;
    }
    derive(q, false);  // once, for the rank test, the foot and the force
    if (on_target) {
      const Eigen::JacobiSVD<LegJacobian> svd(d_.J);
      const auto& sv = svd.singularValues();
      r.status = sv(sv.size() - 1) < opts_.singular_ratio * sv(0) ? IkStatus::Singular : IkStatus::Ok;
    }
    r.q = q;
    r.foot = d_.p;
    r.error = (r.foot - target).norm();
    r.force = force_from_current_derivatives(q);
    const auto [worst, excess] = rom_violation(leg_, {q.data(), static_cast<std::size_t>(n_)});
    r.worst_joint = worst;
    r.rom_excess = excess;
    if (r.status == IkStatus::Ok && worst >= 0 && excess > 1e-9) r.status = IkStatus::OutOfRom;
    r.iterations = iters;
    return r;
  }

  const model::LegModel& leg_;
  const MmpOptions& opts_;
  int n_;
  JointVector k_, mid_;
  FootDerivatives d_;
};

void check_target(const model::LegModel& leg, const Eigen::Vector3d& target) {
  if (!target.allFinite()) throw InputError("IK target for leg " + leg.name + " is not a finite point");
}

}  // namespace

IkResult solve_ik_mmp(const model::LegModel& leg, const Eigen::Vector3d& target, const MmpOptions& opts) {
  check_target(leg, target);
  return Solver(leg, opts).cold(target);
}

IkResult solve_ik_mmp_from(const model::LegModel& leg, const Eigen::Vector3d& target, std::span<const double> q_start,
                           const MmpOptions& opts) {
  check_target(leg, target);
  if (static_cast<int>(q_start.size()) != leg.dof())
    throw InputError("warm start for leg " + leg.name + " needs " + std::to_string(leg.dof()) + " angles");
  JointVector q(leg.dof());
  for (int i = 0; i < leg.dof(); ++i) q(i) = q_start[static_cast<std::size_t>(i)];
  if (!q.allFinite()) return Solver(leg, opts).cold(target);
  return Solver(leg, opts).warm(target, q);
}

}  // namespace blaberus::ik
