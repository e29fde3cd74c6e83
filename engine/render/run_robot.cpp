#include "render/run_robot.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "common/errors.h"

namespace blaberus::render {

RunRobot load_run_robot(const std::filesystem::path& run, const std::string& other_robot_hint) {
  const auto manifest_file = run / "manifest.json";
  std::ifstream in(manifest_file);
  if (!in)
    throw InputError(SourceLoc{manifest_file.string(), 0, 0}, "", "no manifest.json in the run folder",
                     other_robot_hint.empty() ? "give a folder written by blaberus run" : other_robot_hint);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(SourceLoc{manifest_file.string(), 0, 0}, "", std::string("manifest is not valid JSON: ") + e.what(), "");
  }
  const std::string scen = j.value("scenario_file", "");
  if (scen.empty() || !std::filesystem::exists(scen))
    throw InputError(SourceLoc{manifest_file.string(), 0, 0}, "scenario_file", "the run's scenario file '" + scen + "' is not here",
                     (other_robot_hint.empty() ? std::string() : other_robot_hint + " ") + "(run from the folder the run was made in)");
  std::vector<dsl::Override> ov;
  for (const auto& s : j.value("overrides", std::vector<std::string>{})) ov.push_back(dsl::parse_override(s));
  auto loaded = dsl::load_scenario(scen, ov);
  auto m = model::compile_model(loaded.scenario.robot, j.value("rom_set", ""), &loaded.sources);
  auto meshes = mesh::load_robot_meshes(loaded.scenario.robot, m, &loaded.sources, "robot.");
  std::string status = j.value("status", "");
  return RunRobot{std::move(loaded), std::move(m), std::move(meshes), std::move(status)};
}

}  // namespace blaberus::render
