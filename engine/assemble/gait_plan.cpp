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
    // A standing run holds its pose and never follows the paths (a robot with another
    // workspace, such as robots/cockroach.yaml, stands without paths of its own).
    if (loaded.scenario.walking.mode == dsl::WalkingMode::Standing) {
      plan.paths.push_back(path);
      plan.pep_ranges.push_back({path.pep, path.pep});
      continue;
    }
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

std::vector<std::pair<std::string, std::string>> gait_facts(const dsl::Scenario& s) {
  constexpr double kIn = 0.0254;
  const auto& g = s.gait;
  std::vector<std::pair<std::string, std::string>> facts;
  if (g.generator == dsl::GaitGenerator::Tripod) {
    const double stroke = g.front.aep.si - g.front.pep.si;
    const double stance = g.tripod.stance_fraction * g.tripod.period.si;
    facts.emplace_back("gait", fmt::format("pre-planned tripod, period {:g} s, duty factor {:g}", g.tripod.period.si, g.tripod.stance_fraction));
    facts.emplace_back("commanded speed", fmt::format("{:.3g} in/s (front stroke {:g} in in {:g} s of stance)", stroke / stance / kIn,
                                                       stroke / kIn, stance));
  } else {
    facts.emplace_back("gait", "Cruse network");
    std::string speed = fmt::format("{:g} in/s stance, {:g} in/s swing (front legs)", g.speed.si / kIn, g.swing_speed.si / kIn);
    for (const auto& e : g.timeline)
      if (e.speed) speed += fmt::format("; {:g} in/s from {:g} s", e.speed->si / kIn, e.at.si);
    facts.emplace_back("commanded speed", speed);
  }
  return facts;
}

}  // namespace blaberus::assemble
