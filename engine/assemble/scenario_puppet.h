#pragma once
// The scenario's puppet file (walking.puppet.file), read for the scenario's model and checked
// against walking.puppet's limits, for every place that builds the walking controller: the run,
// `blaberus validate` and the board emulator's start pose. So a file that fails the check stops
// everything before a plant is opened and a valve can move.
#include <memory>

#include "dsl/scenario.h"
#include "model/model.h"
#include "puppet/puppet_check.h"
#include "puppet/puppet_file.h"

namespace blaberus::assemble {

// walking.puppet's limits in SI units.
puppet::CheckLimits puppet_limits(const dsl::Scenario& s);

// Null when the scenario names no puppet file. InputError when the file cannot be read, does not
// fit the model, fails the check (each failure at the file's line and column), or is named by a
// scenario the file cannot drive (a task other than walking, standing, a timeline of speed events).
std::shared_ptr<const puppet::PuppetFile> scenario_puppet(const dsl::LoadedScenario& loaded, const model::Model& model);

}  // namespace blaberus::assemble
