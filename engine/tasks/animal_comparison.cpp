#include "tasks/animal_comparison.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/animal_history_csv.h"
#include "common/atomic_file.h"
#include "common/errors.h"
#include "tasks/animal_range_figures.h"
#include "tasks/joint_angle_export.h"

namespace blaberus::tasks {
namespace {

namespace fs = std::filesystem;
using analysis::AngleRange;
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kKey = "output.animal_comparison";

// One angle of joint `i` of `leg` from one convention to another (each convention shifts a
// joint by a fixed offset, so the other joints' values do not matter).
double convert(const model::LegModel& leg, std::size_t i, double q, model::AngleConvention from, model::AngleConvention to) {
  std::vector<double> v(leg.joints.size(), 0.0);
  v[i] = q;
  return model::from_engine(leg, model::to_engine(leg, v, from), to)[i];
}

// The set's range of the joint in the engine convention [rad]; NaN when the set has none.
AngleRange rom_of(const dsl::RobotConfig& robot, const std::string& set, const std::string& leg, const std::string& joint) {
  const auto s = robot.rom.find(set);
  if (s == robot.rom.end()) return {kNaN, kNaN};
  const auto l = s->second.find(leg);
  if (l == s->second.end()) return {kNaN, kNaN};
  const auto j = l->second.find(joint);
  if (j == l->second.end()) return {kNaN, kNaN};
  return {j->second[0].si, j->second[1].si};
}

AngleRange in_convention(const model::LegModel& leg, std::size_t i, AngleRange r, model::AngleConvention to) {
  if (!std::isfinite(r.min)) return r;
  // Every convention is a shift per joint: the ends stay in order.
  return {kDeg * convert(leg, i, r.min, model::AngleConvention::Engine, to), kDeg * convert(leg, i, r.max, model::AngleConvention::Engine, to)};
}

std::vector<std::string> robot_joints(const model::Model& model) {
  std::vector<std::string> names;
  for (const auto& leg : model.legs)
    for (const auto& j : leg.joints) names.push_back(leg.name + "." + j);
  return names;
}

fs::path animal_csv_path(const dsl::LoadedScenario& loaded) {
  const auto& c = *loaded.scenario.output.animal_comparison;
  return dsl::path_from_key(loaded, kKey + ".animal_csv", c.animal_csv);
}

std::string num(double v, const char* f = "{:.3f}") { return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("nan"); }

}  // namespace

void validate_animal_comparison(const dsl::LoadedScenario& loaded, const model::Model& model) {
  if (!loaded.scenario.output.animal_comparison) return;
  const auto& c = *loaded.scenario.output.animal_comparison;
  const auto& robot = loaded.scenario.robot;
  std::vector<Diagnostic> diags;
  auto bad = [&](const std::string& key, const std::string& msg, const std::string& hint) {
    diags.push_back({dsl::source_of(loaded, kKey + "." + key), kKey + "." + key, msg, hint});
  };
  std::string sets;
  for (const auto& [name, set] : robot.rom) sets += (sets.empty() ? "" : ", ") + name;
  for (const auto& [key, set] : {std::pair{"rom", c.rom}, std::pair{"reference_rom", c.reference_rom}})
    if (!robot.rom.contains(set)) bad(key, fmt::format("the robot file has no ROM set '{}'", set), "its sets: " + sets);
  if (!convention_named(c.convention)) bad("convention", "no angle convention '" + c.convention + "'", "engine, appendix, yobotics or cockroach");
  if (c.legs.empty()) bad("legs", "no legs to compare", "e.g. [RF, RM, RR]");
  int animal_joints = 0;
  for (std::size_t i = 0; i < c.legs.size(); ++i) {
    const auto* leg = model.find_leg(c.legs[i]);
    if (!leg) {
      bad("legs", "no leg named '" + c.legs[i] + "'", "RF, RM, RR, LF, LM or LR");
      continue;
    }
    if (std::find(c.legs.begin(), c.legs.begin() + static_cast<long>(i), c.legs[i]) != c.legs.begin() + static_cast<long>(i))
      bad("legs", "leg '" + c.legs[i] + "' is named twice", "");
    for (const auto& j : leg->joints) animal_joints += std::isfinite(rom_of(robot, c.rom, leg->name, j).min) ? 1 : 0;
  }
  if (!c.animal_csv.empty() && !fs::is_regular_file(animal_csv_path(loaded)))
    bad("animal_csv", fmt::format("animal joint-angle file '{}' not found", animal_csv_path(loaded).string()), "a path relative to the file that names it");
  if (diags.empty() && animal_joints == 0)
    bad("rom", fmt::format("ROM set '{}' has no joint of the compared legs", c.rom), "name the set that holds the animal's ranges (Robot V: animal)");
  if (!diags.empty()) throw InputError(std::move(diags));
  if (!c.animal_csv.empty()) (void)analysis::read_animal_history_csv(animal_csv_path(loaded), robot_joints(model));
}

AnimalComparison write_animal_comparison(const dsl::LoadedScenario& loaded, const model::Model& model, const analysis::WalkingTrace& tr,
                                         double t0, double t1, const fs::path& run_dir, const fs::path& figures_dir,
                                         const plot::Formats& formats) {
  const auto& c = *loaded.scenario.output.animal_comparison;
  const auto to = *convention_named(c.convention);
  const double tol = c.tolerance.si * kDeg;
  analysis::AnimalHistory animal;
  if (!c.animal_csv.empty()) animal = analysis::read_animal_history_csv(animal_csv_path(loaded), robot_joints(model));

  // Per compared joint with an animal range: its histories in the block's convention [deg].
  struct Joint {
    const model::LegModel* leg;
    std::size_t i;  // joint index within the leg
    std::size_t trace;  // index in the trace
    std::vector<double> q_des, q;
    analysis::JointAngles in;
  };
  std::vector<Joint> joints;
  for (const auto& leg_name : c.legs) {
    const auto& leg = model.leg(leg_name);
    for (std::size_t i = 0; i < leg.joints.size(); ++i) {
      const std::string name = leg.name + "." + leg.joints[i];
      const auto animal_range = rom_of(loaded.scenario.robot, c.rom, leg.name, leg.joints[i]);
      const auto it = std::find(tr.joint_names.begin(), tr.joint_names.end(), name);
      if (!std::isfinite(animal_range.min) || it == tr.joint_names.end()) continue;  // the animal set has no such joint
      Joint j{&leg, i, static_cast<std::size_t>(it - tr.joint_names.begin()), {}, {}, {}};
      for (const auto& [src, dst] : {std::pair{&tr.q_des[j.trace], &j.q_des}, std::pair{&tr.q[j.trace], &j.q}})
        for (double v : *src) dst->push_back(kDeg * convert(leg, i, v, model::AngleConvention::Engine, to));
      j.in = {name, nullptr, nullptr, in_convention(leg, i, animal_range, to),
              in_convention(leg, i, rom_of(loaded.scenario.robot, c.reference_rom, leg.name, leg.joints[i]), to)};
      joints.push_back(std::move(j));
    }
  }
  std::vector<analysis::JointAngles> inputs;
  for (auto& j : joints) {
    j.in.q_des = &j.q_des;
    j.in.q = &j.q;
    inputs.push_back(j.in);
  }
  AnimalComparison out;
  out.rows = analysis::animal_range_table(tr.t, inputs, t0, t1, tol);
  const int n_short = analysis::joints_short(out.rows);

  // animal_range.csv: one row per joint, the block's convention.
  AtomicOutput csv(run_dir / "animal_range.csv");
  csv.stream() << "joint,convention,samples,commanded_min_deg,commanded_max_deg,measured_min_deg,measured_max_deg,animal_min_deg,animal_max_deg,"
                  "reference_min_deg,reference_max_deg,short_low_deg,short_high_deg,coverage,short\n";
  for (const auto& r : out.rows)
    csv.stream() << fmt::format("{},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{}\n", r.joint, c.convention,
                                r.samples, r.commanded.min, r.commanded.max, r.measured.min, r.measured.max, r.animal.min, r.animal.max,
                                r.reference.min, r.reference.max, r.shortfall.short_low, r.shortfall.short_high, r.shortfall.coverage,
                                r.shortfall.short_of ? 1 : 0);
  csv.commit();

  // The metrics tree, the report rows and table.
  double coverage_sum = 0;
  int covered_n = 0;
  auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  out.json = {{"convention", c.convention}, {"rom", c.rom}, {"reference_rom", c.reference_rom}, {"tolerance_deg", tol},
              {"window_s", {t0, t1}}, {"joints_short", n_short}, {"joints", nlohmann::json::object()}};
  if (!c.animal_csv.empty()) out.json["animal_csv"] = animal.file.string();
  out.metrics.push_back({"joints short of the animal range", static_cast<double>(n_short), "", ""});
  out.table.title = fmt::format("Joints against the animal's walking range (ROM set '{}'), {} convention [deg]", c.rom, c.convention);
  out.table.header = {"joint", "ROM " + c.reference_rom, "commanded", "measured", "animal", "short, low end", "short, high end", "animal range covered"};
  for (const auto& r : out.rows) {
    const auto& s = r.shortfall;
    out.json["joints"][r.joint] = {{"measured_deg", {finite_or_null(r.measured.min), finite_or_null(r.measured.max)}},
                                   {"commanded_deg", {finite_or_null(r.commanded.min), finite_or_null(r.commanded.max)}},
                                   {"animal_deg", {r.animal.min, r.animal.max}},
                                   {"reference_deg", {finite_or_null(r.reference.min), finite_or_null(r.reference.max)}},
                                   {"short_low_deg", finite_or_null(s.short_low)}, {"short_high_deg", finite_or_null(s.short_high)},
                                   {"coverage", finite_or_null(s.coverage)}, {"short", s.short_of}, {"samples", r.samples}};
    record::Metric m{r.joint + " short of the animal range", s.short_low + s.short_high, "deg", ""};
    if (!std::isfinite(m.value)) m.why = "no finite measured sample in the window";
    out.metrics.push_back(m);
    if (std::isfinite(s.coverage)) {
      coverage_sum += s.coverage;
      ++covered_n;
    }
    auto range = [](const AngleRange& a) { return std::isfinite(a.min) ? fmt::format("{:.1f} .. {:.1f}", a.min, a.max) : std::string("-"); };
    out.table.rows.push_back({r.joint, range(r.reference), range(r.commanded), range(r.measured), range(r.animal), num(s.short_low, "{:.1f}"),
                              num(s.short_high, "{:.1f}"), std::isfinite(s.coverage) ? fmt::format("{:.0f} %", 100 * s.coverage) : "n/a"});
  }
  record::Metric cov{"animal range covered, mean over the joints", covered_n ? 100 * coverage_sum / covered_n : kNaN, "%", ""};
  if (!covered_n) cov.why = "no joint has finite measured samples in the window";
  out.metrics.insert(out.metrics.begin() + 1, cov);
  out.table.note = fmt::format("Over the metrics window {:.2f} .. {:.2f} s. A joint is short when an end of the animal's range lies more than "
                               "{:g} deg beyond the measured range; {} of {} are. The same numbers are in animal_range.csv.",
                               t0, t1, tol, n_short, out.rows.size());

  // Figures: the window's samples of each joint, the animal history from the window's start.
  const RangeLabels labels{c.rom == "animal" ? "animal range" : "animal range (" + c.rom + ")",
                           c.reference_rom == "desired" ? "desired ROM" : "ROM " + c.reference_rom};
  fs::create_directories(figures_dir);
  std::vector<std::size_t> in_window;
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] >= t0 && tr.t[k] <= t1) in_window.push_back(k);
  for (std::size_t n = 0; n < joints.size() && !in_window.empty(); ++n) {
    const auto& j = joints[n];
    JointRangeSeries s;
    s.joint = j.in.joint;
    for (auto k : in_window) {
      s.t.push_back(tr.t[k]);
      s.q_des.push_back(j.q_des[k]);
      s.q.push_back(j.q[k]);
    }
    if (const auto a = animal.angles.find(s.joint); a != animal.angles.end())
      for (std::size_t k = 0; k < a->second.size() && t0 + animal.t[k] - animal.t.front() <= t1; ++k) {
        s.animal_t.push_back(t0 + animal.t[k] - animal.t.front());
        s.animal_q.push_back(convert(*j.leg, j.i, a->second[k] / kDeg, model::AngleConvention::Cockroach, to) * kDeg);
      }
    const std::string stem = "animal_range_" + j.leg->name + "_" + j.leg->joints[j.i];
    plot::save_figure(joint_range_figure(s, out.rows[n], c.convention, labels), figures_dir / stem, formats);
    out.figures.push_back(fs::path("figures") / (stem + ".png"));
  }
  if (!out.rows.empty()) {
    plot::save_figure(range_overview_figure(out.rows, c.convention, fmt::format("{} of {} joints short of the animal's walking range", n_short, out.rows.size()), labels),
                      figures_dir / "animal_range", formats);
    out.figures.insert(out.figures.begin(), fs::path("figures") / "animal_range.png");
  }
  return out;
}

}  // namespace blaberus::tasks
