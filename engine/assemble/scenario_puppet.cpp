#include "assemble/scenario_puppet.h"

#include <filesystem>

#include "common/errors.h"

namespace blaberus::assemble {

puppet::CheckLimits puppet_limits(const dsl::Scenario& s) {
  return {.rom_margin = s.walking.puppet.rom_margin.si, .max_joint_speed = s.walking.puppet.max_joint_speed.si};
}

std::shared_ptr<const puppet::PuppetFile> scenario_puppet(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& s = loaded.scenario;
  const std::string key = "walking.puppet.file";
  if (s.walking.puppet.file.empty()) return nullptr;
  if (s.task != dsl::TaskKind::Walking)
    throw InputError(dsl::source_of(loaded, key), key, "a puppet file plays in the walking task only", "task: walking");
  if (s.walking.mode == dsl::WalkingMode::Standing)
    throw InputError(dsl::source_of(loaded, key), key, "standing holds its pose file; a puppet file moves the joints", "walking.mode: air, supported or ground");
  if (!s.gait.timeline.empty())
    throw InputError(dsl::source_of(loaded, "gait.timeline"), "gait.timeline", "a puppet file's targets are fixed; speed events need the gait",
                     "leave out gait.timeline, or make the file with it (blaberus puppet plan)");
  const auto path = dsl::path_from_key(loaded, key, s.walking.puppet.file);
  if (!std::filesystem::is_regular_file(path))
    throw InputError(dsl::source_of(loaded, key), key, "no puppet file at " + path.string(),
                     "a path relative to the file that names it (the scenario's folder for --set); blaberus puppet record | plan write one");
  auto file = std::make_shared<puppet::PuppetFile>(puppet::load_puppet(path, model));
  const auto check = puppet::check_puppet(*file, model, puppet_limits(s));
  if (!check.ok()) throw InputError(puppet::check_diagnostics(*file, check, "walking.puppet"));
  return file;
}

}  // namespace blaberus::assemble
