// blaberus hw check: the first thing to run with the robot connected. Opens the transport, reads
// every channel for a while with every valve closed, and prints the channel table (mean counts
// over the window) with each implausible channel marked; exits 1 if any is, or if the board
// reports its emergency stop or its watchdog.
#include <fmt/format.h>

#include "assemble/hardware_session.h"
#include "cli/commands.h"
#include "cli/hw_channel_table.h"
#include "cli/hw_tools.h"

namespace blaberus::cli {

void add_hw_check(CLI::App* hw) {
  struct Args {
    HwScenarioArgs scenario;
    double seconds = 1.0;
  };
  auto a = std::make_shared<Args>();
  auto* c = hw->add_subcommand("check", "Read every channel of the board for a second (valves closed) and print them; exit 1 if any is implausible.\n"
                                        "Example: blaberus hw check scenarios/hardware_air_walking.yaml");
  add_hw_scenario_options(c, a->scenario);
  c->add_option("--seconds", a->seconds, "how long to read")->capture_default_str()->check(CLI::Range(0.05, 600.0));
  c->callback([a] {
    const auto hw = load_hw_scenario(a->scenario);
    install_hw_stop_signals();
    assemble::HardwareSession session(hw->loaded, hw->model, {});
    session.set_stop(&hw_stop_flag());
    auto& plant = session.plant();
    ChannelFindings findings(plant);
    std::vector<double> sum(static_cast<std::size_t>(plant.channel_map().inputs), 0.0);
    const std::vector<double> closed(static_cast<std::size_t>(session.valve_count()), 0.0);
    std::uint64_t n = 0;
    const auto cycles = std::max(1L, std::lround(a->seconds / session.period()));
    for (long i = 0; i < cycles; ++i) {
      if (!session.cycle(closed)) break;
      findings.add_scan(plant);
      const auto counts = plant.counts();
      for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += counts[k];
      ++n;
    }
    session.safe_state();
    for (auto& v : sum) v /= static_cast<double>(std::max<std::uint64_t>(n, 1));
    const auto link = plant.link();
    fmt::print("hw check: {} ({} inputs, {} outputs), {:.2f} s, {} scans, {} frames dropped\n", plant.board().describe(), plant.channel_map().inputs,
               plant.channel_map().outputs, static_cast<double>(n) * session.period(), plant.scans(), link.dropped());
    if (!session.realtime_warning().empty()) fmt::print("note: {}\n", session.realtime_warning());
    fmt::print("{}", channel_table(plant, sum, findings, {.duties = false}));
    const auto problems = findings.problems(plant);
    const std::string fault = session.fault();
    if (!fault.empty()) fmt::print("hw check stopped: {}\n", fault);
    if (problems.empty() && fault.empty()) {
      fmt::print("hw check: every channel plausible\n");
      return;
    }
    if (!problems.empty()) {
      fmt::print("hw check: {} implausible:\n", problems.size());
      for (const auto& p : problems) fmt::print("  {}\n", p);
    }
    set_exit_code(1);
  });
}

}  // namespace blaberus::cli
