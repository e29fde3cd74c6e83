#pragma once
// The hardware bring-up tools under `blaberus hw` (hw_command.cpp wires them): each opens the
// scenario's board (assemble/hardware_session.h) and ends in its safe state. SIGINT and SIGTERM
// stop a tool at the next control period.
#include <CLI/CLI.hpp>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "model/model.h"

namespace blaberus::cli {

// What every tool takes: the scenario (its hardware: block names the board) and --set overrides.
struct HwScenarioArgs {
  std::string scenario;
  std::vector<std::string> sets;
};
void add_hw_scenario_options(CLI::App* c, HwScenarioArgs& a);

struct HwLoaded {
  dsl::LoadedScenario loaded;
  model::Model model;
};
// Loads and checks the scenario as `blaberus validate` would (InputError, exit 2); the backend is
// taken to be hardware whatever the file says.
std::unique_ptr<HwLoaded> load_hw_scenario(const HwScenarioArgs& a);

// Set by SIGINT / SIGTERM once install_hw_stop_signals() ran.
const std::atomic<bool>& hw_stop_flag();
void install_hw_stop_signals();

void add_hw_check(CLI::App* hw);
void add_hw_monitor(CLI::App* hw);
void add_hw_valves(CLI::App* hw);
void add_hw_calibrate(CLI::App* hw);

}  // namespace blaberus::cli
