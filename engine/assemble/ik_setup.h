#pragma once
// The scenario's `ik:` block as solvers: MMP options, network weights files found relative to the
// file that names them and checked against the leg, and the problems of the block as diagnostics.
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "ik/grid.h"
#include "ik/leg_solver.h"
#include "ik/leg_training.h"
#include "ik/mmp.h"
#include "model/model.h"

namespace blaberus::assemble {

ik::MmpOptions mmp_options(const dsl::MmpConfig& cfg, const model::LegModel& leg);

// Problems with the scenario's `ik:` block for these legs (unknown joints in stiffness_scale,
// missing or unfitting weights files), as diagnostics.
void check_ik_config(const dsl::LoadedScenario& loaded, const model::Model& model, const std::vector<std::string>& legs,
                     std::vector<Diagnostic>& diags);

ik::GridBox grid_box(const dsl::GridBoxConfig& cfg);
// A box's problems (a range written [max, min], too many points) at the key that is wrong.
void check_grid_box(const dsl::LoadedScenario& loaded, const dsl::GridBoxConfig& cfg, const std::string& key,
                    std::vector<Diagnostic>& diags);

// How `ik.cache` trains the network of this (right-side) leg's type.
ik::LegTrainingSettings cache_settings(const dsl::LoadedScenario& loaded, const model::LegModel& leg);

// One solver per named leg, as the scenario's `ik:` block says (InputError if it does not fit).
ik::LegSolver make_leg_solver(const dsl::LoadedScenario& loaded, const model::Model& model, const model::LegModel& leg,
                              dsl::IkMethod method);

}  // namespace blaberus::assemble
