#include "html/run_report_html.h"

#include <fmt/format.h>
#include <sodium.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "common/atomic_file.h"
#include "common/errors.h"
#include "gltf/run_export.h"
#include "html/replay_script.h"
#include "html/report_page.h"
#include "record/signal_scheme.h"
#include "record/signal_table.h"
#include "render/run_robot.h"

namespace blaberus::html {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxSignals = 4;
constexpr std::size_t kMaxPlotPoints = 4000;  // per signal: a plot is a few hundred pixels wide

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(SourceLoc{p.string(), 0, 0}, "", "no report.md in the run folder", "give a folder written by blaberus run");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string base64(const std::string& bytes) {
  std::string out(sodium_base64_ENCODED_LEN(bytes.size(), sodium_base64_VARIANT_ORIGINAL), '\0');
  sodium_bin2base64(out.data(), out.size(), reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                    sodium_base64_VARIANT_ORIGINAL);
  out.resize(out.size() - 1);  // the terminating NUL
  return out;
}


// A plotted signal as {name, unit, t, v}: angles in degrees, at most kMaxPlotPoints samples.
nlohmann::json plot_signal(const record::SignalTable& table, const record::SignalColumn& c) {
  const auto s = table.series(c);
  const bool rad = c.unit == "rad" || c.unit == "rad/s";
  const double scale = rad ? 180 / std::numbers::pi : 1.0;
  const std::size_t stride = std::max<std::size_t>(1, (s.time.size() + kMaxPlotPoints - 1) / kMaxPlotPoints);
  nlohmann::json t = nlohmann::json::array(), v = nlohmann::json::array();
  for (std::size_t i = 0; i < s.time.size(); i += stride) {
    t.push_back(s.time[i]);
    v.push_back(std::isfinite(s.value[i]) ? nlohmann::json(s.value[i] * scale) : nlohmann::json(nullptr));
  }
  std::string unit = c.unit;
  if (rad) unit = c.unit == "rad" ? "deg" : "deg/s";
  return {{"name", c.name}, {"unit", unit}, {"t", std::move(t)}, {"v", std::move(v)}};
}

// The signals to plot: the scenario's list, or the body height (the figure leg's beta angle when
// the body is held, as in air walking) and the figure leg's femur-tibia angle (whichever the run
// has; else its first joint angle).
std::vector<std::string> chosen_signals(const dsl::Scenario& s, const record::SignalTable& table, std::vector<std::string>& notes) {
  std::vector<std::string> names;
  if (!s.output.replay_signals.empty()) {
    for (const auto& n : s.output.replay_signals) {
      if (names.size() == kMaxSignals) {
        notes.push_back(fmt::format("output.replay_signals: only the first {} are plotted", kMaxSignals));
        break;
      }
      if (table.find(n))
        names.push_back(n);
      else
        notes.push_back(fmt::format("output.replay_signals: the run records no signal '{}' (`blaberus signals RUN` lists them)", n));
    }
    return names;
  }
  auto varies = [&](const std::string& n) {
    const auto* c = table.find(n);
    if (!c) return false;
    const auto [lo, hi] = std::minmax_element(c->values.begin(), c->values.end());
    return lo != c->values.end() && *hi - *lo > 1e-9;
  };
  const std::string leg = s.walking.figure_leg;
  for (const std::string& n : {varies("body.z") ? std::string("body.z") : record::joint_signal(leg + ".beta", "q"),
                              record::joint_signal(leg + ".ft", "q")})
    if (table.find(n)) names.push_back(n);
  if (names.empty())
    for (const auto& c : table.columns())
      if (c.name.starts_with("joint.") && c.name.ends_with(".q")) {
        names.push_back(c.name);
        break;
      }
  return names;
}

struct Replay {
  nlohmann::json data = nlohmann::json::object();
  bool shown = false;
  std::string why;
};

Replay replay_of(const fs::path& run, std::vector<std::string>& notes) {
  Replay r;
  const bool has_signals = fs::exists(run / "signals.csv") || fs::exists(run / "signals.h5");
  if (!has_signals) {
    r.why = "This run records no signals, so it has no replay.";
    return r;
  }
  try {
    const auto robot = render::load_run_robot(run);
    const auto table = record::SignalTable::read(run);
    if (!gltf::missing_joint_angles(robot.model, table).empty()) {
      r.why = "This run does not record every joint angle (joint.<LEG>.<joint>.q), so it has no replay.";
      return r;
    }
    const auto& out = robot.loaded.scenario.output;
    gltf::ExportOptions o;
    o.ground = true;
    o.foot_paths = !table.match("leg.*.foot.z").empty();
    o.max_rate = out.replay_rate.si;
    gltf::ExportSummary sum;
    const std::string glb = gltf::export_run_glb(robot, table, o, &sum);
    nlohmann::json signals = nlohmann::json::array();
    for (const auto& n : chosen_signals(robot.loaded.scenario, table, notes)) signals.push_back(plot_signal(table, table.column(n)));
    const double step = sum.samples > 1 ? (sum.end - sum.start) / static_cast<double>(sum.samples - 1) : 0.01;
    r.data = {{"kind", "run"}, {"start", sum.start}, {"end", sum.end}, {"step", step}, {"glb", base64(glb)}, {"signals", std::move(signals)}};
    r.shown = true;
  } catch (const std::exception& e) {
    // The page is still written (report.md's content); it says why the replay is missing.
    r.why = std::string("No replay: ") + e.what();
  }
  return r;
}

}  // namespace

RunPageSummary write_run_report_html(const fs::path& run, const RunPageOptions& options) {
  if (sodium_init() < 0) throw RunError("libsodium failed to initialise");
  RunPageSummary sum;
  PageParts page;
  page.markdown = read_text(run / "report.md");
  Replay replay = replay_of(run, sum.notes);
  sum.replay = replay.shown;
  sum.why_no_replay = replay.why;
  page.data = std::move(replay.data);
  page.data["kind"] = "run";
  if (!replay.shown) page.data["why"] = replay.why;
  if (!sum.notes.empty()) page.data["notes"] = sum.notes;
  if (!options.shared_script.empty()) {
    page.script = options.shared_script;
    std::error_code ec;
    page.script_present = fs::is_regular_file(run / options.shared_script, ec);
  } else {
    page.script_present = copy_replay_script(run);
  }
  sum.script_present = page.script_present;
  const std::string text = report_page(page);
  write_file_atomic(run / "report.html", text);
  sum.bytes = text.size();
  return sum;
}

}  // namespace blaberus::html
