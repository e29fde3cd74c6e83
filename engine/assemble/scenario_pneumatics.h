#pragma once
// The scenario's pneumatics as the engine builds them: the compiled model (with its reach
// warnings said once, on stderr), the integration options and the robot's muscle types.
#include <string>

#include "dsl/scenario.h"
#include "model/model.h"
#include "pneumatics/system.h"

namespace blaberus::assemble {

// InputError naming `robot` when the robot file has no pneumatics section. `announce` prints
// every reach warning as "warning: ..." on stderr.
pneumatics::PneumaticModel scenario_pneumatics(const dsl::LoadedScenario& loaded, const model::Model& model, bool announce);
pneumatics::PneumaticOptions scenario_pneumatic_options(const dsl::Scenario& s);

// A muscle type of the robot by name; InputError naming `key` when absent.
pneumatics::MuscleType scenario_muscle_type(const dsl::LoadedScenario& loaded, const std::string& key, const std::string& name);

}  // namespace blaberus::assemble
