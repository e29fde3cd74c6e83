#include "tasks/pneumatic_setup.h"
#include "tasks/task.h"

#include <fmt/format.h>

#include "common/atomic_file.h"

namespace blaberus::tasks {

pneumatics::PneumaticModel scenario_pneumatics(const dsl::LoadedScenario& loaded, const model::Model& model, bool announce) {
  const auto& robot = loaded.scenario.robot;
  if (!robot.pneumatics)
    throw InputError(source_of(loaded, "robot"), "robot.pneumatics", "the robot has no pneumatics section; this task needs muscles and valves",
                     "see scenarios/robots/robot5.yaml");
  auto pm = pneumatics::compile_pneumatics(*robot.pneumatics, model, loaded.scenario.pneumatics.force_model, &loaded.sources);
  if (announce)
    for (const auto& w : pm.reach_warnings) fmt::print(stderr, "warning: {}\n", w);
  return pm;
}

pneumatics::PneumaticOptions scenario_pneumatic_options(const dsl::Scenario& s) {
  return {s.pneumatics.valve_model, s.pneumatics.substep.si};
}

std::filesystem::path path_from_key(const dsl::LoadedScenario& loaded, const std::string& key, const std::string& value) {
  const std::filesystem::path p(value);
  if (p.is_absolute()) return p;
  const SourceLoc loc = source_of(loaded, key);
  const std::filesystem::path base = loc.line > 0 && !loc.file.empty() ? std::filesystem::path(loc.file).parent_path() : loaded.file.parent_path();
  return base / p;
}

pneumatics::MuscleType scenario_muscle_type(const dsl::LoadedScenario& loaded, const std::string& key, const std::string& name) {
  const auto& robot = loaded.scenario.robot;
  if (!robot.pneumatics)
    throw InputError(source_of(loaded, "robot"), "robot.pneumatics", "the robot has no pneumatics section; this task needs its muscle types");
  const auto it = robot.pneumatics->muscle_types.find(name);
  if (it == robot.pneumatics->muscle_types.end()) {
    std::string known;
    for (const auto& [n, t] : robot.pneumatics->muscle_types) known += (known.empty() ? "" : ", ") + n;
    throw InputError(source_of(loaded, key), key, "no muscle type '" + name + "' in the robot file", "types: " + known);
  }
  return pneumatics::make_muscle_type(name, it->second);
}

void write_columns_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
                       const std::vector<const std::vector<double>*>& columns) {
  AtomicOutput out(path);
  auto& os = out.stream();
  for (std::size_t i = 0; i < header.size(); ++i) os << (i ? "," : "") << header[i];
  os << "\n";
  const std::size_t n = columns.empty() ? 0 : columns[0]->size();
  std::string line;
  for (std::size_t r = 0; r < n; ++r) {
    line.clear();
    for (std::size_t c = 0; c < columns.size(); ++c) fmt::format_to(std::back_inserter(line), "{}{}", c ? "," : "", (*columns[c])[r]);
    line += "\n";
    os << line;
  }
  out.commit();
}

}  // namespace blaberus::tasks
