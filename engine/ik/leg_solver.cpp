#include "ik/leg_solver.h"

namespace blaberus::ik {

LegSolver LegSolver::mmp(const model::LegModel& leg, MmpOptions opts) {
  joint_stiffness(leg, opts);  // refuses a bad stiffness now, not at the first target
  LegSolver s(leg);
  s.opts_ = std::move(opts);
  return s;
}

LegSolver LegSolver::network(const model::LegModel& leg, NetworkWeights w) {
  LegSolver s(leg);
  s.net_.emplace(leg, std::move(w));
  return s;
}

JointVector LegSolver::solve(const Eigen::Vector3d& target) {
  if (net_) {
    status_ = IkStatus::Ok;
    return net_->solve(target);
  }
  const IkResult r = previous_ ? solve_ik_mmp_from(*leg_, target, as_span(*previous_), opts_) : solve_ik_mmp(*leg_, target, opts_);
  status_ = r.status;
  // Only a pose on target seeds the next warm start; an unreachable target restarts cold.
  if (r.on_target()) previous_ = r.q;
  else previous_.reset();
  return r.q;
}

}  // namespace blaberus::ik
