#include "assemble/scenario_pneumatics.h"

#include <fmt/format.h>

#include "common/errors.h"

namespace blaberus::assemble {

pneumatics::PneumaticModel scenario_pneumatics(const dsl::LoadedScenario& loaded, const model::Model& model, bool announce) {
  const auto& robot = loaded.scenario.robot;
  if (!robot.pneumatics)
    throw InputError(dsl::source_of(loaded, "robot"), "robot.pneumatics", "the robot has no pneumatics section; this task needs muscles and valves",
                     "see scenarios/robots/robot5.yaml");
  auto pm = pneumatics::compile_pneumatics(*robot.pneumatics, model, loaded.scenario.pneumatics.force_model, &loaded.sources);
  if (announce)
    for (const auto& w : pm.reach_warnings) fmt::print(stderr, "warning: {}\n", w);
  return pm;
}

pneumatics::PneumaticOptions scenario_pneumatic_options(const dsl::Scenario& s) {
  return {s.pneumatics.valve_model, s.pneumatics.substep.si};
}

pneumatics::MuscleType scenario_muscle_type(const dsl::LoadedScenario& loaded, const std::string& key, const std::string& name) {
  const auto& robot = loaded.scenario.robot;
  if (!robot.pneumatics)
    throw InputError(dsl::source_of(loaded, "robot"), "robot.pneumatics", "the robot has no pneumatics section; this task needs its muscle types");
  const auto it = robot.pneumatics->muscle_types.find(name);
  if (it == robot.pneumatics->muscle_types.end()) {
    std::string known;
    for (const auto& [n, t] : robot.pneumatics->muscle_types) known += (known.empty() ? "" : ", ") + n;
    throw InputError(dsl::source_of(loaded, key), key, "no muscle type '" + name + "' in the robot file", "types: " + known);
  }
  return pneumatics::make_muscle_type(name, it->second);
}

}  // namespace blaberus::assemble
