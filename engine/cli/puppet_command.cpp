// blaberus puppet: puppet files (puppet/puppet_file.h), joint targets against time that the
// walking controller plays instead of its gait (walking.puppet.file). `record` takes them from a
// finished run, `plan` from a scenario's gait and IK with no plant, `check` says whether a file
// may move the scenario's robot (the check every playback runs first).
#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "assemble/puppet_plan.h"
#include "assemble/puppet_record.h"
#include "assemble/scenario_puppet.h"
#include "cli/commands.h"
#include "common/errors.h"
#include "dsl/scenario.h"
#include "puppet/puppet_check.h"
#include "tasks/task.h"

namespace blaberus::cli {
namespace {

struct PuppetArgs {
  std::string input;  // record: the run; plan, check: the scenario
  std::string file;   // record, plan: -o; check: the puppet file
  double rate = 0;
  double duration = 0;
  std::vector<std::string> sets;
};

// The scenario with its overrides and the model its task compiles (the task's ROM set), without
// the checks of a run: a puppet file is planned or checked for a scenario that need not run here
// (the hardware backend's key file may live on the robot's computer).
struct ScenarioModel {
  dsl::LoadedScenario loaded;
  model::Model model;
};

ScenarioModel scenario_model(const PuppetArgs& a) {
  std::vector<dsl::Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(dsl::parse_override(s));
  auto loaded = dsl::load_scenario(a.input, overrides);
  const auto rom = tasks::task_entry(loaded.scenario.task).rom(loaded.scenario);
  auto model = model::compile_model(loaded.scenario.robot, rom.set, &loaded.sources, rom.key);
  return {std::move(loaded), std::move(model)};
}

std::string summary(const puppet::PuppetFile& p) {
  return fmt::format("{} rows at {} Hz, {:.3f} s, {} joints{}", p.rows(), p.rate, p.duration(), p.joints.size(),
                     std::count(p.has_stance.begin(), p.has_stance.end(), true) ? " and stance" : "");
}

void run_record(const PuppetArgs& a) {
  const auto r = assemble::record_puppet(a.input, a.rate);
  if (!r.status.empty() && r.status != "complete")
    fmt::print(stderr, "warning: the run's status is {}: the file holds the targets it recorded until it stopped\n", r.status);
  puppet::write_puppet(a.file, r.file);
  fmt::print("wrote {}: {}, {}\n", a.file, summary(r.file), r.file.source);
}

void run_plan(const PuppetArgs& a) {
  const auto sm = scenario_model(a);
  const auto p = assemble::plan_puppet(sm.loaded, sm.model, a.rate, a.duration);
  puppet::write_puppet(a.file, p);
  fmt::print("wrote {}: {}, {}\n", a.file, summary(p), p.source);
  // Planning is not permission: say at once whether the file would pass before a playback.
  const auto check = puppet::check_puppet(p, sm.model, assemble::puppet_limits(sm.loaded.scenario));
  if (!check.ok()) fmt::print(stderr, "warning: the file fails the check a playback runs first (blaberus puppet check {} {})\n", a.input, a.file);
}

void run_check(const PuppetArgs& a) {
  const auto sm = scenario_model(a);
  const auto p = puppet::load_puppet(a.file, sm.model);
  const auto check = puppet::check_puppet(p, sm.model, assemble::puppet_limits(sm.loaded.scenario));
  if (!p.robot.empty() && p.robot != sm.model.name)
    fmt::print(stderr, "warning: the file was made for robot {}, the scenario's is {} (its joints and ROM are what is checked)\n", p.robot, sm.model.name);
  fmt::print("{}", puppet::check_report(p, check));
  if (!check.ok()) throw InputError(puppet::check_diagnostics(p, check, "walking.puppet"));
}

}  // namespace

void add_puppet_command(CLI::App& app) {
  auto* c = app.add_subcommand("puppet", "Puppet files: joint targets against time that walking.puppet.file plays instead of the gait");
  c->require_subcommand(1);
  auto rec = std::make_shared<PuppetArgs>();
  auto* r = c->add_subcommand("record", "Write the joint targets a finished run recorded as a puppet file.\n"
                                        "Example: blaberus puppet record output/air_walking_tripod-20261213T080102Z-3fa2c1 -o output/walk.puppet.csv");
  r->add_option("run", rec->input, "run folder, or its signals.csv / signals.h5")->required()->check(CLI::ExistingPath);
  r->add_option("-o,--output", rec->file, "the puppet file to write")->required();
  r->add_option("--rate", rec->rate, "rows per second [Hz]; default: the run's log rate; a lower rate resamples")->check(CLI::PositiveNumber);
  r->callback([rec] { run_record(*rec); });

  auto plan = std::make_shared<PuppetArgs>();
  auto* p = c->add_subcommand("plan", "Plan a puppet file offline: the scenario's gait and IK stepped with no plant.\n"
                                      "Example: blaberus puppet plan scenarios/air_walking_tripod.yaml -o output/tripod.puppet.csv --duration 3");
  p->add_option("scenario", plan->input, "scenario file")->required()->check(CLI::ExistingFile);
  p->add_option("-o,--output", plan->file, "the puppet file to write")->required();
  p->add_option("--rate", plan->rate, "rows per second [Hz]; default: gait.log_rate; it divides gait.control_rate")->check(CLI::PositiveNumber);
  p->add_option("--duration", plan->duration, "seconds of targets; default: walking.duration")->check(CLI::PositiveNumber);
  p->add_option("--set", plan->sets, "override a key: --set key.path=value (repeatable)");
  p->callback([plan] { run_plan(*plan); });

  auto chk = std::make_shared<PuppetArgs>();
  auto* k = c->add_subcommand("check", "Check a puppet file against a scenario's robot: every target inside the active ROM\n"
                                       "(+ walking.puppet.rom_margin) and no joint faster than walking.puppet.max_joint_speed.\n"
                                       "Exit 2 naming the first offending row, joint, value and limit per joint.\n"
                                       "Example: blaberus puppet check scenarios/air_walking_tripod.yaml output/walk.puppet.csv");
  k->add_option("scenario", chk->input, "scenario file (the robot, its ROM set and the limits)")->required()->check(CLI::ExistingFile);
  k->add_option("file", chk->file, "the puppet file")->required()->check(CLI::ExistingFile);
  k->add_option("--set", chk->sets, "override a key, e.g. walking.puppet.max_joint_speed=300deg/s");
  k->callback([chk] { run_check(*chk); });
}

}  // namespace blaberus::cli
