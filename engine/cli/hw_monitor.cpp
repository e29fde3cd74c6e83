// blaberus hw monitor: a live table of every channel (hw_channel_table.h) while the valves stay
// closed, redrawn every refresh with the flags of the scans since the last one; on a terminal it
// redraws in place, elsewhere (a log, a test) it prints one frame after another.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "assemble/hardware_session.h"
#include "common/errors.h"
#include "cli/hw_channel_table.h"
#include "cli/hw_tools.h"

namespace blaberus::cli {

void add_hw_monitor(CLI::App* hw) {
  struct Args {
    HwScenarioArgs scenario;
    double refresh = 0.2, seconds = 0;
    bool plain = false;
  };
  auto a = std::make_shared<Args>();
  auto* c = hw->add_subcommand("monitor", "A live table of every channel (angles, pressures, duties, flags), valves closed, until Ctrl-C.\n"
                                          "Example: blaberus hw monitor scenarios/hardware_air_walking.yaml --refresh 0.2");
  add_hw_scenario_options(c, a->scenario);
  c->add_option("--refresh", a->refresh, "seconds between redraws")->capture_default_str()->check(CLI::Range(0.01, 60.0));
  c->add_option("--seconds", a->seconds, "stop after this long (0: until Ctrl-C)")->capture_default_str()->check(CLI::Range(0.0, 1e6));
  c->add_flag("--plain", a->plain, "print frame after frame instead of redrawing (the default when stdout is not a terminal)");
  c->callback([a] {
    const auto hw = load_hw_scenario(a->scenario);
    install_hw_stop_signals();
    assemble::HardwareSession session(hw->loaded, hw->model, {});
    session.set_stop(&hw_stop_flag());
    auto& plant = session.plant();
    const bool redraw = !a->plain && isatty(STDOUT_FILENO);
    const std::vector<double> closed(static_cast<std::size_t>(session.valve_count()), 0.0);
    const auto per_frame = std::max(1L, std::lround(a->refresh / session.period()));
    const auto frames = a->seconds > 0 ? std::max(1L, std::lround(a->seconds / a->refresh)) : -1L;
    std::vector<double> counts(static_cast<std::size_t>(plant.channel_map().inputs));
    for (long f = 0; frames < 0 || f < frames; ++f) {
      ChannelFindings findings(plant);
      bool ok = true;
      for (long i = 0; i < per_frame && ok; ++i) {
        ok = session.cycle(closed);
        if (ok) findings.add_scan(plant);
      }
      const auto now = plant.counts();
      std::copy(now.begin(), now.end(), counts.begin());
      const auto link = plant.link();
      std::string frame = fmt::format("hw monitor t={:.3f} s  {}  scans {}  dropped {}  newest scan {:.1f} ms ago  valves closed{}\n", session.seconds(),
                                      plant.board().describe(), plant.scans(), link.dropped(), plant.seconds_since_scan() * 1e3,
                                      redraw ? "  (Ctrl-C to stop)" : "");
      frame += channel_table(plant, counts, findings, {.duties = true});
      if (!ok) frame += "hw monitor stopped: " + session.fault() + "\n";
      fmt::print("{}{}{}", redraw ? "\x1b[H\x1b[2J" : "", frame, redraw ? "" : "\n");
      std::fflush(stdout);
      if (!ok) {
        if (session.fault() != "interrupted") throw RunError(session.fault());
        return;
      }
    }
  });
}

}  // namespace blaberus::cli
