#include "pneumatics/reflex_budget.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blaberus::pneumatics {
namespace {

// Joint j's torque from one line's muscles at gauge pressure p, the robot at q.
double line_torque(const PneumaticModel& pm, const PressureLine& line, double p, const std::vector<double>& q, int j) {
  std::vector<double> tau(q.size(), 0.0);
  for (const auto& m : line.muscles)
    add_muscle_torque(m, muscle_force(pm.types[static_cast<std::size_t>(m.type)], pm.force_model, p, muscle_contraction(m, q.data())), q.data(),
                      tau.data());
  return tau[static_cast<std::size_t>(j)];
}

}  // namespace

std::vector<ReflexBudget> reflex_budget(const PneumaticModel& pm, int samples) {
  std::vector<double> mid;
  for (const auto& j : pm.joints) mid.push_back(0.5 * (j.rom_min + j.rom_max));
  const double supply = pm.supply.regulator_absolute - pm.atmosphere;
  std::vector<ReflexBudget> out;
  for (int j = 0; j < pm.joint_count(); ++j) {
    const auto& act = pm.joints[static_cast<std::size_t>(j)];
    const auto& flex = pm.lines[static_cast<std::size_t>(2 * j)];
    const auto& ext = pm.lines[static_cast<std::size_t>(2 * j + 1)];
    ReflexBudget b;
    b.joint = act.name;
    constexpr double inf = std::numeric_limits<double>::infinity();
    double fl[2] = {inf, -inf}, ex[2] = {inf, -inf};
    std::vector<double> q = mid;
    for (int i = 0; i < samples; ++i) {
      const double qj = act.rom_min + (act.rom_max - act.rom_min) * i / (samples - 1);
      q[static_cast<std::size_t>(j)] = qj;
      const double pf = flex.reflex_pressure_at(qj), pe = ext.reflex_pressure_at(qj);
      fl[0] = std::min(fl[0], pf), fl[1] = std::max(fl[1], pf);
      ex[0] = std::min(ex[0], pe), ex[1] = std::max(ex[1], pe);
      // Towards flexion the extensor holds back with its reflex pressure, and the reverse.
      const double full_flex = line_torque(pm, flex, supply, q, j), full_ext = line_torque(pm, ext, supply, q, j);
      const double cost_flex = line_torque(pm, ext, pe, q, j), cost_ext = line_torque(pm, flex, pf, q, j);
      b.co_contraction_torque = std::max({b.co_contraction_torque, std::abs(cost_flex), std::abs(cost_ext)});
      if (std::abs(full_flex) > 0) b.capacity_kept = std::min(b.capacity_kept, (std::abs(full_flex) - std::abs(cost_flex)) / std::abs(full_flex));
      if (std::abs(full_ext) > 0) b.capacity_kept = std::min(b.capacity_kept, (std::abs(full_ext) - std::abs(cost_ext)) / std::abs(full_ext));
    }
    b.flexor_min_gauge[0] = fl[0], b.flexor_min_gauge[1] = fl[1];
    b.extensor_min_gauge[0] = ex[0], b.extensor_min_gauge[1] = ex[1];
    out.push_back(b);
  }
  return out;
}

}  // namespace blaberus::pneumatics
