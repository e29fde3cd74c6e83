// blaberus plot RUN --signal PATTERN: draw recorded signals of a finished run again, without
// re-running it. One panel per unit (never two units on one axis), in the seed's units unless
// --unit says otherwise; titled with the scenario's name.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli/commands.h"
#include "cli/display_units.h"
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
  std::vector<std::string> units;
  std::string title;
  std::string size = "1000x750";
  int dpi = 100;
};

std::string safe_stem(const std::string& pattern) {
  std::string s;
  for (char c : pattern) s += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ? c : '_';
  return s;
}

// The scenario's name from the run's manifest; the folder name when there is none.
std::string scenario_name(const std::filesystem::path& run) {
  std::ifstream in(run / "manifest.json");
  const auto m = nlohmann::json::parse(in, nullptr, false);
  if (m.is_object() && m.contains("scenario") && m["scenario"].is_object() && m["scenario"].contains("name") &&
      m["scenario"]["name"].is_string())
    return m["scenario"]["name"].get<std::string>();
  return std::filesystem::path(run).filename().string();
}

std::pair<int, int> parse_size(const std::string& text) {
  static const std::regex form(R"((\d{2,5})x(\d{2,5}))");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw InputError(SourceLoc{"--size", 0, 0}, "", "expected WIDTHxHEIGHT in pixels at 100 dpi, got '" + text + "'", "e.g. --size 1000x750");
  return {std::stoi(m[1]), std::stoi(m[2])};
}

plot::Formats parse_formats(const std::vector<std::string>& names) {
  plot::Formats formats{false, false, false};
  for (const auto& f : names) {
    if (f == "png") formats.png = true;
    else if (f == "svg") formats.svg = true;
    else if (f == "pdf") formats.pdf = true;
    else throw InputError({{{"--format", 0, 0}, "", "unknown figure format '" + f + "'", "png | svg | pdf"}});
  }
  return formats;
}

void run_plot(const PlotArgs& a) {
  const auto table = record::SignalTable::read(a.run);
  const plot::Formats formats = parse_formats(a.formats);
  const auto size = parse_size(a.size);
  const int width = size.first, height = size.second;
  if (a.dpi < 50 || a.dpi > 1200) throw InputError(SourceLoc{"--dpi", 0, 0}, "", fmt::format("dpi {} is outside 50..1200", a.dpi), "");

  // One panel per drawn unit, in the order the signals come.
  struct Panel {
    DisplayUnit unit;
    std::vector<plot::Series> series;
  };
  std::vector<Panel> panels;
  std::vector<std::string> recorded_units;
  for (const auto& pattern : a.signals)
    for (const auto* col : table.select(pattern)) {
      const DisplayUnit u = display_unit(col->unit, a.units);
      if (std::find(recorded_units.begin(), recorded_units.end(), col->unit) == recorded_units.end()) recorded_units.push_back(col->unit);
      auto it = std::find_if(panels.begin(), panels.end(), [&](const Panel& p) { return p.unit.name == u.name; });
      if (it == panels.end()) it = panels.insert(panels.end(), Panel{u, {}});
      const auto s = table.series(*col);
      std::vector<double> y(s.value.size());
      for (std::size_t i = 0; i < y.size(); ++i) y[i] = s.value[i] * u.scale;
      it->series.push_back({col->name, s.time, std::move(y), plot::Series::Line, -1, 2.0});
    }
  for (const auto& w : a.units)
    if (std::none_of(recorded_units.begin(), recorded_units.end(), [&](const std::string& r) { return same_dimension(w, r); }))
      throw InputError(SourceLoc{"--unit", 0, 0}, "", fmt::format("no drawn signal can be shown in '{}'", w),
                       fmt::format("the signals drawn are in {}", fmt::join(recorded_units, ", ")));

  const std::string title = !a.title.empty() ? a.title : fmt::format("{}: {}", scenario_name(a.run), fmt::join(a.signals, ", "));
  auto panel_figure = [](const Panel& p) {
    plot::Figure f;
    f.series = p.series;
    f.xlabel = "time [s]";
    f.ylabel = p.unit.quantity.empty() ? fmt::format("[{}]", p.unit.name) : fmt::format("{} [{}]", p.unit.quantity, p.unit.name);
    return f;
  };
  const std::filesystem::path stem =
      a.out.empty() ? std::filesystem::path(a.run) / "figures" / ("plot_" + safe_stem(a.signals.front())) : std::filesystem::path(a.out);
  std::filesystem::create_directories(stem.parent_path());
  // PNG in pixels scaled by dpi / 100 (text with it); SVG and PDF in points at the given size.
  const double scale = a.dpi / 100.0;
  auto save = [&](plot::Formats which, double k) {
    if (!which.png && !which.svg && !which.pdf) return;
    if (panels.size() == 1) {
      plot::Figure f = panel_figure(panels.front());
      f.title = title;
      f.width_px = static_cast<int>(std::lround(width * k));
      f.height_px = static_cast<int>(std::lround(height * k));
      f.font_scale = k;
      plot::save_figure(f, stem, which);
    } else {
      plot::MultiFigure mf;
      mf.title = title;
      mf.share_x = true;
      for (const auto& p : panels) mf.panels.push_back(panel_figure(p));
      mf.width_px = static_cast<int>(std::lround(width * k));
      mf.height_px = static_cast<int>(std::lround(height * k));
      mf.font_scale = k;
      plot::save_figure(mf, stem, which);
    }
  };
  save({formats.png, false, false}, scale);
  save({false, formats.svg, formats.pdf}, 1.0);
  std::size_t n = 0;
  for (const auto& p : panels) n += p.series.size();
  fmt::print("{} signal(s) drawn in {} panel(s): {}.*\n", n, panels.size(), stem.string());
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto args = std::make_shared<PlotArgs>();
  auto* c = app.add_subcommand("plot", "Draw recorded signals of a finished run (signals.csv or signals.h5), one panel per unit.\n"
                                       "Example: blaberus plot output/walk-20261213T101500Z-3fa2c1 --signal 'joint.RF.*.q'");
  c->add_option("run", args->run, "run folder")->required()->check(CLI::ExistingDirectory);
  c->add_option("--signal", args->signals, "signal name or glob (* within a name part, ** across parts); repeatable")->required();
  c->add_option("-o,--out", args->out, "output file stem (default: RUN/figures/plot_<first pattern>)");
  c->add_option("--format", args->formats, "png | svg | pdf (repeatable)")->capture_default_str();
  c->add_option("--unit", args->units, "draw signals of this unit's dimension in it (repeatable): deg | rad | kPa | psi | in | mm | ...; "
                                       "default deg, kPa, in, in/s");
  c->add_option("--title", args->title, "figure title (default: the scenario's name and the patterns)");
  c->add_option("--size", args->size, "WIDTHxHEIGHT in pixels at 100 dpi (points in SVG and PDF)")->capture_default_str();
  c->add_option("--dpi", args->dpi, "PNG resolution: pixels and text scale by dpi/100")->capture_default_str();
  c->callback([args] { run_plot(*args); });
}

}  // namespace blaberus::cli
