// blaberus plot RUN --signal PATTERN: draw recorded signals of a finished run again, without
// re-running it.
#include <fmt/format.h>

#include "cli/commands.h"
#include "common/errors.h"
#include "plot/figure.h"
#include "record/signal_table.h"

namespace blaberus::cli {
namespace {

struct PlotArgs {
  std::string run;
  std::vector<std::string> signals;
  std::string out;
  std::vector<std::string> formats{"png", "svg"};
};

std::string safe_stem(const std::string& pattern) {
  std::string s;
  for (char c : pattern) s += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ? c : '_';
  return s;
}

void run_plot(const PlotArgs& a) {
  const auto table = record::SignalTable::read(a.run);
  plot::Formats formats{false, false, false};
  for (const auto& f : a.formats) {
    if (f == "png") formats.png = true;
    else if (f == "svg") formats.svg = true;
    else if (f == "pdf") formats.pdf = true;
    else throw InputError({{{"--format", 0, 0}, f, "unknown figure format '" + f + "'", "png | svg | pdf"}});
  }
  plot::Figure fig;
  std::vector<std::string> units;
  for (const auto& pattern : a.signals) {
    for (const auto* col : table.select(pattern)) {
      const auto s = table.series(*col);
      fig.series.push_back({col->name, s.time, s.value, plot::Series::Line, -1, 2.0});
      if (std::find(units.begin(), units.end(), col->unit) == units.end()) units.push_back(col->unit);
    }
  }
  fig.title = fmt::format("{}: {}", std::filesystem::path(a.run).filename().string(), fmt::join(a.signals, ", "));
  fig.xlabel = "time [s]";
  fig.ylabel = fmt::format("[{}]", fmt::join(units, ", "));
  const std::filesystem::path stem =
      a.out.empty() ? std::filesystem::path(a.run) / "figures" / ("plot_" + safe_stem(a.signals.front())) : std::filesystem::path(a.out);
  std::filesystem::create_directories(stem.parent_path());
  plot::save_figure(fig, stem, formats);
  fmt::print("{} signal(s) drawn: {}.*\n", fig.series.size(), stem.string());
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto args = std::make_shared<PlotArgs>();
  auto* c = app.add_subcommand("plot", "Draw recorded signals of a finished run (signals.csv or signals.h5).\n"
                                       "Example: blaberus plot output/walk-20261213T101500Z-3fa2c1 --signal 'joint.RF.*.q'");
  c->add_option("run", args->run, "run folder")->required()->check(CLI::ExistingDirectory);
  c->add_option("--signal", args->signals, "signal name or glob (* within a name part, ** across parts); repeatable")->required();
  c->add_option("-o,--out", args->out, "output file stem (default: RUN/figures/plot_<first pattern>)");
  c->add_option("--format", args->formats, "png | svg | pdf (repeatable)")->capture_default_str();
  c->callback([args] { run_plot(*args); });
}

}  // namespace blaberus::cli
