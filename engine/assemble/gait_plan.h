#pragma once
// The scenario's foot paths, checked against the workspace before a run, and the Cruse
// network's initial phases: what the walking controller's gait is built from.
#include <string>
#include <utility>
#include <vector>

#include "dsl/scenario.h"
#include "gait/foot_path.h"
#include "gait/path_check.h"
#include "model/model.h"

namespace blaberus::assemble {

struct GaitPlan {
  std::vector<gait::FootPath> paths;       // per leg, canonical order
  std::vector<gait::PepRange> pep_ranges;  // where a PEP target may go (cruse)
  gait::PathReport report;                 // warnings: points inside the margin
};

// Checks every leg's nominal cycle and the swings from the ends of its PEP range; a point beyond
// the ROM plus margin is an InputError at gait.<type> naming the leg and the point.
GaitPlan plan_gait(const dsl::LoadedScenario& loaded, const model::Model& model);

// What the gait was told to do, for the report's "Run" list: the generator with its period or
// network, and the commanded stance speed of the front legs (with the timeline's changes).
std::vector<std::pair<std::string, std::string>> gait_facts(const dsl::Scenario& s);

// The initial phase of each leg: gait.cruse.initial_phases, or random from the scenario seed.
std::vector<double> initial_phases(const dsl::Scenario& s);

}  // namespace blaberus::assemble
