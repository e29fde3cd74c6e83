#include "assemble/gait_plan.h"

#include <fmt/format.h>

#include <random>

#include "common/errors.h"

namespace blaberus::assemble {

GaitPlan plan_gait(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& g = loaded.scenario.gait;
  GaitPlan plan;
  for (const auto& leg : model.legs) {
    const gait::FootPath path = gait::foot_path(g, leg);
    const std::string key = "gait." + leg.type;
    if (!(path.stroke() > 0) || !(path.zmax >= path.ground))
      throw InputError(dsl::source_of(loaded, key), key,
                       fmt::format("leg {}: the AEP must lie ahead of the PEP and zmax at or above the ground", leg.name),
                       "stance runs from aep back to pep");
    const gait::WorkspaceCheck ws(leg, g.workspace_margin.si);
    gait::check_points(ws, gait::cycle_points(path, 24), "nominal cycle", plan.report);
    gait::PepRange range{path.pep, path.pep};
    if (!plan.report.error && g.generator == dsl::GaitGenerator::Cruse) {
      range = gait::pep_range(ws, path, g.cruse.min_stroke.si);
      gait::check_points(ws, gait::swing_points(path, range.lo, 16), "swing from the lowest PEP target", plan.report);
      gait::check_points(ws, gait::swing_points(path, range.hi, 16), "swing from the highest PEP target", plan.report);
    }
    if (plan.report.error)
      throw InputError(dsl::source_of(loaded, key), key, plan.report.error->str() + ", beyond the workspace margin",
                       fmt::format("move the path into the workspace of ROM set '{}' or raise gait.workspace_margin", model.rom_set));
    plan.paths.push_back(path);
    plan.pep_ranges.push_back(range);
  }
  return plan;
}

std::vector<double> initial_phases(const dsl::Scenario& s) {
  if (!s.gait.cruse.initial_phases.empty()) return s.gait.cruse.initial_phases;
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> p(6);
  for (auto& v : p) v = u(rng);
  return p;
}

}  // namespace blaberus::assemble
