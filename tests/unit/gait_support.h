#pragma once
// Shared by the gait tests: Robot V's default foot paths and the Cruse network run on an ideal
// plant (each tick's measured foot x is the previous tick's target, as the kinematic plant
// reports it), without IK, so many starts stay cheap.
#include <random>
#include <vector>

#include "gait/cruse.h"
#include "analysis/gait_metrics.h"
#include "gait/path_check.h"
#include "test_support.h"

namespace blaberus::test {

inline std::vector<gait::FootPath> default_paths(const model::Model& m, const dsl::GaitConfig& cfg = {}) {
  std::vector<gait::FootPath> out;
  for (const auto& leg : m.legs) out.push_back(gait::foot_path(cfg, leg));
  return out;
}

inline std::vector<gait::PepRange> workspace_pep_ranges(const model::Model& m, const dsl::GaitConfig& cfg = {}) {
  std::vector<gait::PepRange> out;
  for (const auto& leg : m.legs) {
    const gait::WorkspaceCheck ws(leg, cfg.workspace_margin.si);
    out.push_back(gait::pep_range(ws, gait::foot_path(cfg, leg), cfg.cruse.min_stroke.si));
  }
  return out;
}

inline void run_ideal(gait::Gait& g, double duration, double dt = 1e-3) {
  std::vector<double> measured(static_cast<std::size_t>(g.leg_count()));
  for (int i = 0; i < g.leg_count(); ++i) measured[static_cast<std::size_t>(i)] = g.legs()[static_cast<std::size_t>(i)].target.x();
  const auto steps = static_cast<long>(duration / dt + 0.5);
  for (long k = 1; k <= steps; ++k) {
    g.step(static_cast<double>(k) * dt, dt, measured);
    for (int i = 0; i < g.leg_count(); ++i) measured[static_cast<std::size_t>(i)] = g.legs()[static_cast<std::size_t>(i)].target.x();
  }
}

inline std::vector<double> random_phases(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> p(6);
  for (auto& v : p) v = u(rng);
  return p;
}

}  // namespace blaberus::test
