#include "pneumatics/torque_capacity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pneumatics/force_model.h"

namespace blaberus::pneumatics {
namespace {

// The joint torque of one line at `gauge` with its partner vented.
double line_torque(const PneumaticModel& pm, const PressureLine& line, double gauge, const std::vector<double>& q) {
  std::vector<double> tau(pm.joints.size(), 0.0);
  for (const auto& m : line.muscles)
    add_muscle_torque(m, muscle_force(pm.types[static_cast<std::size_t>(m.type)], pm.force_model, gauge, muscle_contraction(m, q.data())),
                      q.data(), tau.data());
  return tau[static_cast<std::size_t>(line.joint)];
}

// Most torque each way at q: each line alone at the supply.
std::pair<double, double> both_ways(const PneumaticModel& pm, int j, double supply_gauge, const std::vector<double>& q) {
  double pos = 0, neg = 0;
  for (int role = 0; role < 2; ++role) {
    const double t = line_torque(pm, pm.lines[static_cast<std::size_t>(2 * j + role)], supply_gauge, q);
    pos = std::max(pos, t);
    neg = std::min(neg, t);
  }
  return {pos, neg};
}

}  // namespace

std::vector<JointCapacity> torque_capacity(const PneumaticModel& pm, const std::vector<double>& q, int rom_samples) {
  const double supply_gauge = pm.supply.regulator_absolute - pm.atmosphere;
  std::vector<JointCapacity> out(pm.joints.size());
  for (int j = 0; j < pm.joint_count(); ++j) {
    auto& c = out[static_cast<std::size_t>(j)];
    std::tie(c.toward_positive, c.toward_negative) = both_ways(pm, j, supply_gauge, q);
    if (rom_samples == 0) {  // the pose only
      c.weakest_positive = c.toward_positive;
      c.weakest_negative = c.toward_negative;
      continue;
    }
    c.weakest_positive = std::numeric_limits<double>::infinity();
    c.weakest_negative = -std::numeric_limits<double>::infinity();
    const auto& a = pm.joints[static_cast<std::size_t>(j)];
    std::vector<double> qs = q;
    for (int k = 0; k < std::max(2, rom_samples); ++k) {
      qs[static_cast<std::size_t>(j)] = a.rom_min + (a.rom_max - a.rom_min) * k / (std::max(2, rom_samples) - 1);
      const auto [pos, neg] = both_ways(pm, j, supply_gauge, qs);
      c.weakest_positive = std::min(c.weakest_positive, pos);
      c.weakest_negative = std::max(c.weakest_negative, neg);
    }
  }
  return out;
}

double capacity_use(double needed, double toward_positive, double toward_negative) {
  if (needed == 0) return 0;
  const double cap = needed > 0 ? toward_positive : -toward_negative;
  return cap > 0 ? std::abs(needed) / cap : std::numeric_limits<double>::infinity();
}

}  // namespace blaberus::pneumatics
