#pragma once
// What the pneumatic tasks share: the scenario's compiled pneumatics (with its reach warnings
// said once, on stderr), file paths relative to where a key was written, and column CSVs.
#include <filesystem>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "model/model.h"
#include "pneumatics/system.h"

namespace blaberus::tasks {

// InputError naming `robot` when the robot file has no pneumatics section. `announce` prints
// every reach warning as "warning: ..." on stderr.
pneumatics::PneumaticModel scenario_pneumatics(const dsl::LoadedScenario& loaded, const model::Model& model, bool announce);
pneumatics::PneumaticOptions scenario_pneumatic_options(const dsl::Scenario& s);

// A path written at `key`, taken relative to the file that wrote it.
std::filesystem::path path_from_key(const dsl::LoadedScenario& loaded, const std::string& key, const std::string& value);

// A muscle type of the robot by name; InputError naming `key` when absent.
pneumatics::MuscleType scenario_muscle_type(const dsl::LoadedScenario& loaded, const std::string& key, const std::string& name);

// Columns of equal length under a header line ("t [s]", "p_gauge [kPa]"), written atomically.
void write_columns_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
                       const std::vector<const std::vector<double>*>& columns);


}  // namespace blaberus::tasks
