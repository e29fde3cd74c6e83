#include "sim/inverse_statics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "pneumatics/system.h"
#include "sim/static_balance.h"

namespace blaberus::sim {

using Eigen::Vector3d;

StaticLoad static_load(const model::Model& model, const RobotDynamics& rd, const std::vector<double>& q,
                       const std::vector<char>& on_ground, double load_share, double gravity) {
  const auto placed = place_links(model, rd, q);
  const std::vector<Vector3d> feet = feet_in_body(model, q);
  const Vector3d com = robot_com(rd, placed);
  const double W = load_share * rd.total_mass() * gravity;

  StaticLoad out;
  out.foot_force.assign(feet.size(), 0.0);
  std::vector<int> active;
  for (std::size_t l = 0; l < feet.size(); ++l)
    if (on_ground[l]) active.push_back(static_cast<int>(l));
  // Minimum-norm forces for sum f = W, sum f x = W x_com, sum f y = W y_com; a foot that comes
  // out pulling is dropped and the rest solved again.
  while (!active.empty() && W > 0) {
    Eigen::MatrixXd A(3, static_cast<Eigen::Index>(active.size()));
    for (std::size_t k = 0; k < active.size(); ++k) {
      const Vector3d& p = feet[static_cast<std::size_t>(active[k])];
      A.col(static_cast<Eigen::Index>(k)) << 1.0, p.x(), p.y();
    }
    const Vector3d b(W, W * com.x(), W * com.y());
    const Eigen::VectorXd f = A.completeOrthogonalDecomposition().solve(b);
    const Eigen::Index worst = [&] { Eigen::Index i; f.minCoeff(&i); return i; }();
    if (f(worst) >= 0) {
      for (std::size_t k = 0; k < active.size(); ++k) out.foot_force[static_cast<std::size_t>(active[k])] = f(static_cast<Eigen::Index>(k));
      break;
    }
    active.erase(active.begin() + worst);
  }

  out.torque.assign(rd.links.size(), 0.0);
  const Vector3d g(0, 0, -gravity);
  for (std::size_t i = 0; i < rd.links.size(); ++i) {
    const auto& li = rd.links[i];
    const Vector3d& p = placed[i].pivot;
    const Vector3d& a = placed[i].axis;
    double ext = 0;
    // Every link of the same leg from i outwards (links of a leg are consecutive, proximal first).
    for (std::size_t k = i; k < rd.links.size() && rd.links[k].leg == li.leg; ++k)
      ext += a.dot((placed[k].com - p).cross(rd.links[k].mass * g));
    const auto leg = static_cast<std::size_t>(li.leg);
    ext += a.dot((feet[leg] - p).cross(Vector3d(0, 0, out.foot_force[leg])));
    out.torque[i] = -ext;
  }
  return out;
}

Precharge precharge_pressures(const pneumatics::PneumaticModel& pm, const std::vector<double>& q, const std::vector<double>& torque,
                              double base_gauge) {
  const double top = pm.supply.regulator_absolute - pm.atmosphere;
  Precharge out;
  out.gauge.assign(static_cast<std::size_t>(pm.line_count()), base_gauge);
  out.torque_error.assign(q.size(), 0.0);
  std::vector<double> tau(q.size());
  auto torque_of = [&](int joint) {
    const auto s = pneumatics::initial_state(pm, q, out.gauge);
    pneumatics::joint_torques(pm, s, q, tau);
    return tau[static_cast<std::size_t>(joint)];
  };
  // u in [-1, 1]: +1 fills the flexor to the supply and vents the extensor, -1 the reverse.
  auto set = [&](int joint, double u) {
    auto& f = out.gauge[static_cast<std::size_t>(2 * joint)];
    auto& e = out.gauge[static_cast<std::size_t>(2 * joint + 1)];
    f = u >= 0 ? base_gauge + u * (top - base_gauge) : base_gauge * (1 + u);
    e = u <= 0 ? base_gauge - u * (top - base_gauge) : base_gauge * (1 - u);
  };
  for (int pass = 0; pass < 2; ++pass)
    for (int j = 0; j < pm.joint_count(); ++j) {
      const double want = torque[static_cast<std::size_t>(j)];
      const double flex = pm.joints[static_cast<std::size_t>(j)].flexion;
      double lo = -1, hi = 1;  // torque * flexion grows with u
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        set(j, mid);
        (torque_of(j) * flex < want * flex ? lo : hi) = mid;
      }
      set(j, 0.5 * (lo + hi));
      out.torque_error[static_cast<std::size_t>(j)] = torque_of(j) - want;
    }
  return out;
}

}  // namespace blaberus::sim
