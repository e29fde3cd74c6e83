#pragma once
// The scenario's foot paths, checked against the workspace before a run, and the Cruse
// network's initial phases: what the walking controller's gait is built from.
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

// The initial phase of each leg: gait.cruse.initial_phases, or random from the scenario seed.
std::vector<double> initial_phases(const dsl::Scenario& s);

}  // namespace blaberus::assemble
