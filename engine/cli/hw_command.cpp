// blaberus hw: tools for the real robot's I/O board. `hw keygen FILE` writes the shared key the
// udp and serial transports authenticate every frame with (hardware/PROTOCOL.md), readable only
// by its owner; the same file goes to the board (blaberus-board reads the scenario's key_file).
// The bring-up tools (check, monitor, valves, calibrate) live in hw_*.cpp.
#include <fmt/format.h>

#include <csignal>
#include <filesystem>

#include "cli/commands.h"
#include "cli/hw_tools.h"
#include "common/errors.h"
#include "link/link_key.h"
#include "tasks/task.h"

namespace blaberus::cli {
namespace {

std::atomic<bool> g_hw_stop{false};
extern "C" void on_hw_stop(int) { g_hw_stop = true; }

void add_keygen(CLI::App* hw) {
  auto file = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  auto* keygen = hw->add_subcommand("keygen", "Write a new random link key (64 hex characters, mode 0600).\nExample: blaberus hw keygen output/board.key");
  keygen->add_option("file", *file, "where to write the key")->required();
  keygen->add_flag("--force", *force, "replace an existing key file");
  keygen->callback([file, force] {
    const std::filesystem::path p(*file);
    if (std::filesystem::exists(p) && !*force)
      throw InputError(SourceLoc{p.string()}, "", "the key file exists; a new key would lock out every board that has the old one", "--force to replace it");
    if (!p.parent_path().empty()) std::filesystem::create_directories(p.parent_path());
    if (*force) std::filesystem::remove(p);
    hardware::write_key_file(p.string(), hardware::LinkKey::generate());
    fmt::print("wrote a new link key to {} (mode 0600); give the board the same file\n", p.string());
  });
}

}  // namespace

void add_hw_scenario_options(CLI::App* c, HwScenarioArgs& a) {
  c->add_option("scenario", a.scenario, "a scenario whose hardware: block names the board (e.g. scenarios/hardware_air_walking.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--set", a.sets, "override a key: --set key.path=value (repeatable)");
}

std::unique_ptr<HwLoaded> load_hw_scenario(const HwScenarioArgs& a) {
  std::vector<dsl::Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(dsl::parse_override(s));
  overrides.push_back(dsl::parse_override("backend=hardware"));
  auto out = std::make_unique<HwLoaded>();
  out->loaded = dsl::load_scenario(a.scenario, overrides);
  out->model = tasks::compile_and_validate(out->loaded);
  return out;
}

const std::atomic<bool>& hw_stop_flag() { return g_hw_stop; }

void install_hw_stop_signals() {
  std::signal(SIGINT, on_hw_stop);
  std::signal(SIGTERM, on_hw_stop);
}

void add_hw_command(CLI::App& app) {
  auto* hw = app.add_subcommand("hw", "Tools for the real robot's I/O board: its link key and the bring-up tools");
  hw->require_subcommand(1);
  add_keygen(hw);
  add_hw_check(hw);
  add_hw_monitor(hw);
  add_hw_valves(hw);
  add_hw_calibrate(hw);
}

}  // namespace blaberus::cli
