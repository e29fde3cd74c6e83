// blaberus signals RUN [PATTERN]: what a run recorded, by name, with the unit, the number of
// samples and their rate, so a user finds the names `plot --signal` takes.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "cli/commands.h"
#include "record/signal_table.h"

namespace blaberus::cli {
namespace {

struct SignalsArgs {
  std::string run;
  std::string pattern = "**";
};

// Mean sampling rate over the signal's own samples (decimated signals are slower).
std::string rate_of(const record::Series& s) {
  if (s.time.size() < 2) return "-";
  const double span = s.time.back() - s.time.front();
  if (!(span > 0)) return "-";
  const double hz = static_cast<double>(s.time.size() - 1) / span;
  return fmt::format("{:.4g} Hz", std::round(hz * 1e3) / 1e3);
}

void run_signals(const SignalsArgs& a) {
  const auto table = record::SignalTable::read(a.run);
  const auto columns = table.select(a.pattern);
  std::size_t name_w = 6, unit_w = 4;
  for (const auto* c : columns) {
    name_w = std::max(name_w, c->name.size());
    unit_w = std::max(unit_w, c->unit.size());
  }
  fmt::print("{:<{}}  {:<{}}  {:>8}  {:>10}  {}\n", "signal", name_w, "unit", unit_w, "samples", "rate", "description");
  for (const auto* c : columns) {
    const auto s = table.series(*c);
    fmt::print("{:<{}}  {:<{}}  {:>8}  {:>10}  {}\n", c->name, name_w, c->unit, unit_w, s.time.size(), rate_of(s), c->description);
  }
  fmt::print("{} of {} signals in {} ({} rows)\n", columns.size(), table.columns().size(), table.source().string(), table.rows());
}

}  // namespace

void add_signals_command(CLI::App& app) {
  auto args = std::make_shared<SignalsArgs>();
  auto* c = app.add_subcommand("signals", "List the signals a run recorded (signals.csv or signals.h5): name, unit, samples, rate.\n"
                                          "Units are SI (rad, m, Pa gauge for line pressures, L at standard conditions for air).\n"
                                          "Example: blaberus signals output/walk-20261213T101500Z-3fa2c1 'joint.RF.**'");
  c->add_option("run", args->run, "run folder, or a signals.csv / signals.h5 file")->required()->check(CLI::ExistingPath);
  c->add_option("pattern", args->pattern, "name or glob (* within a name part, ** across parts)")->capture_default_str();
  c->callback([args] { run_signals(*args); });
}

}  // namespace blaberus::cli
