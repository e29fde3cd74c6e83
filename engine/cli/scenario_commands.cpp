// blaberus validate | resolve | schema: the scenario language without running anything.
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "dsl/scenario.h"
#include "dsl/tree.h"
#include "mesh/robot_meshes.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "study/study_runner.h"
#include "tasks/task.h"

namespace blaberus::cli {
namespace {

struct ScenarioArgs {
  std::vector<std::string> files;
  std::vector<std::string> sets;
  bool json = false;
  bool robot = false;  // validate: the files are robot files
};

std::vector<dsl::Override> overrides(const std::vector<std::string>& sets) {
  std::vector<dsl::Override> o;
  for (const auto& s : sets) o.push_back(dsl::parse_override(s));
  return o;
}

// Loads, types and compiles the model, so "valid" means the run would start.
dsl::LoadedScenario check(const std::string& file, const std::vector<dsl::Override>& o) {
  auto loaded = dsl::load_scenario(file, o);
  tasks::compile_and_validate(loaded);
  return loaded;
}

// A robot file (scenarios/robots/*.yaml) has neither `task` nor `robot` and writes keys only a
// robot has: told apart by them, so `blaberus validate scenarios/robots/*.yaml` checks robot
// files as what they are. (`pneumatics` is in both: a scenario's run settings, a robot's muscles.)
bool looks_like_robot_file(const std::string& file) {
  const dsl::Node tree = dsl::parse_yaml_file(file);
  if (!tree.is_map() || tree.find("task") || tree.find("robot")) return false;
  for (const char* key : {"legs", "rom", "default_rom", "body", "meshes"})
    if (tree.find(key)) return true;
  return false;
}

// Types the robot file and compiles its model under every ROM set it names, its pneumatics and
// its meshes: "valid" means any scenario could use it.
void check_robot(const std::string& file, const std::vector<std::string>& sets) {
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(file, overrides(sets), &sources);
  const auto model = model::compile_model(cfg, "", &sources);
  for (const auto& [set, rom] : cfg.rom) (void)model::compile_model(cfg, set, &sources);
  if (cfg.pneumatics) (void)pneumatics::compile_pneumatics(*cfg.pneumatics, model, dsl::ForceModelKind::Sarosi, &sources);
  (void)mesh::load_robot_meshes(cfg, model, &sources, "robot.");
}

void run_validate(const ScenarioArgs& a) {
  int bad = 0;
  for (const auto& f : a.files) {
    try {
      if (!a.robot && study::is_study_file(f)) {
        const auto plan = study::checked_study(f, true);
        fmt::print("{}: ok (study, {} variants of {})\n", f, plan.variants.size(), plan.base.filename().string());
      } else if (a.robot || looks_like_robot_file(f)) {
        check_robot(f, a.sets);
        fmt::print("{}: ok (robot file)\n", f);
      } else {
        check(f, overrides(a.sets));
        fmt::print("{}: ok\n", f);
      }
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      ++bad;
    }
  }
  if (bad) {
    fmt::print(stderr, "{} of {} file(s) have errors\n", bad, a.files.size());
    set_exit_code(2);
  }
}

void run_resolve(const ScenarioArgs& a) {
  const auto loaded = check(a.files.at(0), overrides(a.sets));
  nlohmann::json j = dsl::resolved_json(loaded.scenario);
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    // YAML is a superset of JSON; block-style output would need a YAML emitter for little gain.
    std::cout << "# resolved scenario (SI units), from " << a.files[0] << "\n" << j.dump(2) << "\n";
  }
}

}  // namespace

void add_scenario_commands(CLI::App& app) {
  auto args = std::make_shared<ScenarioArgs>();
  auto* v = app.add_subcommand("validate", "Check scenario and robot files without running them (exit 2 if any has errors).\n"
                                           "Example: blaberus validate scenarios/*.yaml scenarios/robots/*.yaml");
  v->add_option("files", args->files, "scenario or robot files (a file without `task` that describes legs is a robot file)")
      ->required()
      ->check(CLI::ExistingFile);
  v->add_option("--set", args->sets, "override a key, e.g. workspace.samples_per_joint=5 (robot.legs.front.femur=5in for a robot file)");
  v->add_flag("--robot", args->robot, "the files are robot files");
  v->callback([args] { run_validate(*args); });

  auto rargs = std::make_shared<ScenarioArgs>();
  auto* r = app.add_subcommand("resolve", "Print the fully resolved scenario (extends, robot, params, --set applied; SI units).\n"
                                          "Example: blaberus resolve scenarios/workspace_front.yaml --json");
  r->add_option("file", rargs->files, "scenario file")->required()->expected(1)->check(CLI::ExistingFile);
  r->add_option("--set", rargs->sets, "override a key");
  r->add_flag("--json", rargs->json, "JSON only (no comment line)");
  r->callback([rargs] { run_resolve(*rargs); });

  auto* s = app.add_subcommand("schema", "Print the JSON Schema of the scenario language (for editors and validators).\n"
                                         "Example: blaberus schema > blaberus.schema.json");
  auto robot_only = std::make_shared<bool>(false);
  s->add_flag("--robot", *robot_only, "the schema of a robot file instead");
  s->callback([robot_only] {
    nlohmann::json j = *robot_only ? dsl::robot_schema() : dsl::scenario_schema();
    std::cout << j.dump(2) << "\n";
  });
}

}  // namespace blaberus::cli
