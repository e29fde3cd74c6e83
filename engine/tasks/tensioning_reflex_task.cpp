// The tensioning reflex against buckling in air walking (seed section 8.5.3, figures 82-86): the
// same scenario runs without and with the reflex from the same initial state, at the buckling
// model's collapse force and at each further scale of it the scenario asks for, and the leg's
// joint-angle and foot-position errors are compared. Air walking is chaotic, so each case can be
// an ensemble (tensioning_reflex.members, the joint damping nudged per member) compared by its
// paired ratios. The seed: with the reflex "all RF joint errors and the foot error shrink".
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "analysis/walking_metrics.h"
#include "analysis/walking_trace.h"
#include "assemble/controller_run.h"
#include "assemble/gait_plan.h"
#include "assemble/scenario_pneumatics.h"
#include "common/atomic_file.h"
#include "common/errors.h"
#include "pneumatics/muscle_slack.h"
#include "pneumatics/reflex_budget.h"
#include "record/signal_scheme.h"
#include "plot/figure.h"
#include "record/columns_csv.h"
#include "tasks/figure_formats.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct ReflexRun {
  double scale = 1;
  bool reflex = false;
  int member = 0;
  std::string status;
  nlohmann::json metrics;
  analysis::WalkingTrace trace;
  std::vector<pneumatics::LineSlack> slack;  // the leg's lines: how often slack and buckled
};

// The scenario with the reflex switched, every muscle type's collapse force scaled, and the
// joint damping of ensemble member k nudged by k 1e-4 (step_convergence.py's members do the same).
dsl::LoadedScenario variant(const dsl::LoadedScenario& loaded, bool reflex, double scale, int member) {
  dsl::LoadedScenario v = loaded;
  v.scenario.pneumatics.tensioning_reflex = reflex;
  for (auto& [name, type] : v.scenario.robot.pneumatics->muscle_types) type.buckling.collapse_force.si *= scale;
  auto& damping = v.scenario.dynamics.joint_damping.si;
  damping = damping > 0 ? damping * (1 + member * 1e-4) : member * 1e-5;  // a factor would leave zero damping the same
  return v;
}

struct MeanAndError {
  double mean = 0, standard_error = 0;
};

MeanAndError mean_and_error(const std::vector<double>& x) {
  MeanAndError m;
  for (const double v : x) m.mean += v / static_cast<double>(x.size());
  if (x.size() < 2) return m;
  double ss = 0;
  for (const double v : x) ss += (v - m.mean) * (v - m.mean);
  m.standard_error = std::sqrt(ss / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
  return m;
}

// Before the trace takes the joint columns: per line of the leg, how often a muscle was slack or
// buckled, from the true angles and the line pressures after the settle time.
std::vector<pneumatics::LineSlack> leg_slack(const dsl::LoadedScenario& v, const TaskContext& ctx, const record::MemorySink& memory,
                                             const std::string& leg) {
  const auto pm = assemble::scenario_pneumatics(v, ctx.model, false);
  auto column = [&](const std::string& name) -> const record::MemorySink::Column& {
    const auto* c = memory.find(name);
    if (!c || c->v.empty()) throw RunError(fmt::format("tensioning_reflex: the run did not record '{}'", name));
    return *c;
  };
  std::vector<std::vector<double>> q, p;
  for (const auto& j : pm.joints) q.push_back(column(record::joint_signal(j.name, "q_true")).v);
  std::vector<int> lines;
  for (const auto& line : pm.lines) {
    p.push_back(column(record::line_signal(line.name, "p_gauge")).v);
    if (line.name.starts_with(leg + ".")) lines.push_back(static_cast<int>(p.size()) - 1);
  }
  const auto& t = *column(record::line_signal(pm.lines.front().name, "p_gauge")).t;
  const auto first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), v.scenario.walking.settle.si) - t.begin());
  return pneumatics::line_slack(pm, q, p, lines, first);
}

// plan: the scenario's gait plan, the same for every run (the variants change no gait key).
ReflexRun run_one(TaskContext& ctx, const assemble::GaitPlan& plan, bool reflex, double scale, int member) {
  const auto v = variant(ctx.loaded, reflex, scale, member);
  record::SignalRegistry registry;
  const auto& s = v.scenario;
  const int decimation = static_cast<int>(std::llround(s.gait.control_rate.si / s.gait.log_rate.si));
  std::vector<std::string> keep = walking_analysed_signals();
  keep.push_back("line.**");
  assemble::ControllerRun run(v, ctx.model, plan, registry, {decimation, keep, {}, s.output.signals});
  const auto result = run.run({.duration = s.walking.duration.si,
                               .duration_key = "walking.duration",
                               .stop = &ctx.stop,
                               .progress = &ctx.progress,
                               .progress_label = fmt::format("{} reflex, collapse x{:g}, member {}", reflex ? "with" : "without", scale, member)});
  ReflexRun r;
  r.scale = scale;
  r.reflex = reflex;
  r.member = member;
  r.status = std::string(seam::to_string(result.status));
  r.slack = leg_slack(v, ctx, run.memory(), s.tensioning_reflex.leg);
  r.trace = analysis::walking_trace_from_signals(run.memory(), run.rig().plant().layout(), run.rig().feet_meet_ground());
  r.trace.settle = s.walking.settle.si;
  r.trace.cycle_period = s.gait.generator == dsl::GaitGenerator::Tripod ? s.gait.tripod.period.si : 0.0;
  r.metrics = analysis::walking_metrics(r.trace);
  if (result.status == seam::RunStatus::Faulted)
    throw RunError(fmt::format("tensioning_reflex: the run {} the reflex at collapse x{:g} (member {}) did not finish: {}", reflex ? "with" : "without",
                               scale, member, result.summary()));
  return r;
}

double json_number(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

}  // namespace

void validate_tensioning_reflex(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& s = loaded.scenario;
  auto bad = [&](const std::string& key, const std::string& what, const std::string& fix) {
    throw InputError(dsl::source_of(loaded, key), key, what, fix);
  };
  if (!s.robot.pneumatics) bad("robot", "the robot file has no pneumatics: there is no reflex to compare", "use robots/robot5.yaml");
  if (s.walking.mode != dsl::WalkingMode::Air) bad("walking.mode", "the reflex comparison is air walking (seed figures 83-86)", "walking: {mode: air}");
  if (s.tensioning_reflex.collapse_scales.empty()) bad("tensioning_reflex.collapse_scales", "no collapse-force scale to run", "collapse_scales: [1]");
  if (!model.find_leg(s.tensioning_reflex.leg)) bad("tensioning_reflex.leg", "no leg named '" + s.tensioning_reflex.leg + "'", "RF, RM, RR, LF, LM or LR");
  bool buckles = false;
  for (const auto& [name, t] : s.robot.pneumatics->muscle_types) buckles |= t.buckling.enabled;
  if (!buckles)
    bad("robot.pneumatics.muscle_types", "no muscle type has buckling enabled: the reflex guards against buckling",
        "buckling: {enabled: true, ...} in the muscle type");
  validate_walking(loaded, model);
}

bool run_tensioning_reflex(TaskContext& ctx) {
  const auto& s = ctx.loaded.scenario;
  const auto& cfg = s.tensioning_reflex;
  const std::string& leg = cfg.leg;
  const auto members = static_cast<std::size_t>(cfg.members);
  const auto plan = assemble::plan_gait(ctx.loaded, ctx.model);
  // runs[(scale * 2 + reflex) * members + member]
  std::vector<ReflexRun> runs;
  for (const double scale : cfg.collapse_scales)
    for (const bool reflex : {false, true})
      for (std::size_t k = 0; k < members; ++k) {
        runs.push_back(run_one(ctx, plan, reflex, scale, static_cast<int>(k)));
        if (ctx.stop) return false;
      }
  ctx.progress.finish();

  // Per case (scale, reflex): the leg's mean absolute joint errors and mean foot error, averaged
  // over the members; per scale the paired with / without ratios, their mean and standard error.
  const auto& joints0 = runs.front().metrics["joints"];
  std::vector<std::string> joint_names;
  for (auto it = joints0.begin(); it != joints0.end(); ++it)
    if (it.value().value("leg", "") == leg) joint_names.push_back(it.key());
  nlohmann::json out = {{"leg", leg}, {"members", members}, {"runs", nlohmann::json::array()}, {"by_collapse_scale", nlohmann::json::array()}};
  record::Table table;
  table.title = fmt::format("{} tracking without and with the tensioning reflex (mean absolute error after {:g} s{})", leg, s.walking.settle.si,
                            members > 1 ? fmt::format(", mean of {} runs", members) : "");
  table.header = {"collapse force"};
  table.header.push_back("reflex");
  for (const auto& j : joint_names) table.header.push_back(j.substr(j.find('.') + 1) + " [deg]");
  table.header.push_back("foot [in]");
  table.header.push_back("slack, worst line");
  table.header.push_back("buckled, worst line");
  table.note = "slack: share of the time some muscle of the line was pushed shorter than it would be free at the line's pressure (below "
               "the reflex minimum); buckled: pushed beyond its collapse force. Per line in reflex_comparison.json.";
  record::Table ratios;
  ratios.title = fmt::format("{} error with / without the reflex{}", leg, members > 1 ? fmt::format(" (mean and standard error of {} paired runs)", members) : "");
  ratios.header = {"collapse force"};
  for (const auto& j : joint_names) ratios.header.push_back(j.substr(j.find('.') + 1));
  ratios.header.push_back("foot");
  ratios.note = "below 1: the reflex cuts the error; the seed (figures 84 and 86): every joint and the foot below 1. Each cell is the mean of "
                "the members' own with / without ratios (a pair shares its damping nudge), so it differs slightly from the ratio of the "
                "tracking table's means.";
  double base_collapse = 0;
  for (const auto& [name, t] : s.robot.pneumatics->muscle_types) base_collapse = std::max(base_collapse, t.buckling.collapse_force.si);
  auto worst = [](const ReflexRun& r, bool buckled) {
    double w = 0;
    for (const auto& l : r.slack) w = std::max(w, buckled ? l.buckled_share : l.slack_share);
    return w;
  };
  auto foot_of = [&](const ReflexRun& r) { return json_number(r.metrics["feet"][leg]["mean_norm_in"]); };
  auto joint_of = [&](const ReflexRun& r, const std::string& name) { return json_number(r.metrics["joints"][name]["mean_abs_deg"]); };
  for (const auto& r : runs) {
    nlohmann::json j = {{"collapse_scale", r.scale}, {"reflex", r.reflex}, {"member", r.member}, {"status", r.status}, {"joints_mean_abs_deg", nlohmann::json::object()}};
    for (const auto& name : joint_names) j["joints_mean_abs_deg"][name] = joint_of(r, name);
    j["foot_mean_in"] = foot_of(r);
    j["lines"] = nlohmann::json::object();
    for (const auto& l : r.slack) j["lines"][l.line] = {{"slack_share", l.slack_share}, {"buckled_share", l.buckled_share}, {"min_gauge_pa", l.min_gauge}};
    out["runs"].push_back(j);
  }
  std::vector<record::Metric> metrics;
  for (std::size_t si = 0; si < cfg.collapse_scales.size(); ++si) {
    const double scale = cfg.collapse_scales[si];
    auto case_runs = [&](bool reflex) {
      std::vector<const ReflexRun*> v;
      for (std::size_t k = 0; k < members; ++k) v.push_back(&runs[(si * 2 + (reflex ? 1 : 0)) * members + k]);
      return v;
    };
    const auto off = case_runs(false), on = case_runs(true);
    auto group_mean = [](const std::vector<const ReflexRun*>& group, auto f) {
      std::vector<double> x;
      for (const auto* r : group) x.push_back(f(*r));
      return mean_and_error(x).mean;
    };
    for (const auto* group : {&off, &on}) {
      auto mean_of = [&](auto f) { return group_mean(*group, f); };
      std::vector<std::string> row{fmt::format("{:g} N (x{:g})", base_collapse * scale, scale), group == &on ? "with" : "without"};
      for (const auto& name : joint_names) row.push_back(fmt::format("{:.2f}", mean_of([&](const ReflexRun& r) { return joint_of(r, name); })));
      row.push_back(fmt::format("{:.3f}", mean_of(foot_of)));
      row.push_back(fmt::format("{:.1f} %", 100 * mean_of([&](const ReflexRun& r) { return worst(r, false); })));
      row.push_back(fmt::format("{:.1f} %", 100 * mean_of([&](const ReflexRun& r) { return worst(r, true); })));
      table.rows.push_back(std::move(row));
    }
    auto paired = [&](auto f) {
      std::vector<double> x;
      for (std::size_t k = 0; k < members; ++k) x.push_back(f(*on[k]) / f(*off[k]));
      return mean_and_error(x);
    };
    auto cell = [&](const MeanAndError& m) { return members > 1 ? fmt::format("{:.3f} ± {:.3f}", m.mean, m.standard_error) : fmt::format("{:.3f}", m.mean); };
    nlohmann::json c = {{"collapse_scale", scale},
                        {"joint_error_ratio", nlohmann::json::object()},
                        {"joint_error_ratio_standard_error", nlohmann::json::object()}};
    std::vector<std::string> ratio_row{fmt::format("{:g} N (x{:g})", base_collapse * scale, scale)};
    int shrunk = 0, shrunk_resolved = 0;
    for (const auto& name : joint_names) {
      const auto m = paired([&](const ReflexRun& r) { return joint_of(r, name); });
      c["joint_error_ratio"][name] = m.mean;
      c["joint_error_ratio_standard_error"][name] = m.standard_error;
      ratio_row.push_back(cell(m));
      shrunk += m.mean < 1.0;
      shrunk_resolved += members > 1 && m.mean + 2 * m.standard_error < 1.0;
    }
    const auto foot = paired(foot_of);
    ratio_row.push_back(cell(foot));
    ratios.rows.push_back(std::move(ratio_row));
    c["joints_improved"] = shrunk;
    c["joints_improved_by_two_standard_errors"] = shrunk_resolved;
    c["joints"] = joint_names.size();
    c["foot_error_ratio"] = foot.mean;
    c["foot_error_ratio_standard_error"] = foot.standard_error;
    const std::string at = fmt::format("collapse x{:g}", scale);
    metrics.push_back({fmt::format("{} joints whose error shrinks with the reflex, {}", leg, at), static_cast<double>(shrunk), "",
                       fmt::format("all {} (figs. 83-86)", joint_names.size())});
    if (members > 1)
      metrics.push_back({fmt::format("{} joints whose error shrinks by more than two standard errors, {}", leg, at), static_cast<double>(shrunk_resolved),
                         "", ""});
    metrics.push_back({fmt::format("{} foot error with / without the reflex, {}", leg, at), foot.mean, "", "below 1"});
    auto buckled_percent = [&](const ReflexRun& r) { return 100 * worst(r, true); };
    metrics.push_back({fmt::format("{} time buckled, worst line, without the reflex, {}", leg, at), group_mean(off, buckled_percent), "%", ""});
    metrics.push_back({fmt::format("{} time buckled, worst line, with the reflex, {}", leg, at), group_mean(on, buckled_percent), "%", "none"});
    out["by_collapse_scale"].push_back(c);
  }
  // What the reflex costs, offline: per joint's two lines over its range of motion.
  const auto pm = assemble::scenario_pneumatics(ctx.loaded, ctx.model, false);
  record::Table budget;
  budget.title = "Reflex minimum pressures per line over each joint's range and what they cost (offline, buckling model of the robot file)";
  budget.header = {"joint", "flexor min [kPa]", "extensor min [kPa]", "co-contraction [N m]", "net torque kept"};
  budget.note = "min: the lowest..highest reflex pressure (gauge) over the range of motion, the other joints at mid range; "
                "co-contraction: the largest torque the antagonist's reflex pressure takes from a full-supply move; "
                "kept: the smallest share of that move's torque left.";
  out["budget"] = nlohmann::json::array();
  for (const auto& b : pneumatics::reflex_budget(pm)) {
    budget.rows.push_back({b.joint, fmt::format("{:.0f}..{:.0f}", b.flexor_min_gauge[0] / 1e3, b.flexor_min_gauge[1] / 1e3),
                           fmt::format("{:.0f}..{:.0f}", b.extensor_min_gauge[0] / 1e3, b.extensor_min_gauge[1] / 1e3),
                           fmt::format("{:.2f}", b.co_contraction_torque), fmt::format("{:.0f} %", 100 * b.capacity_kept)});
    out["budget"].push_back({{"joint", b.joint},
                             {"flexor_min_gauge_pa", {b.flexor_min_gauge[0], b.flexor_min_gauge[1]}},
                             {"extensor_min_gauge_pa", {b.extensor_min_gauge[0], b.extensor_min_gauge[1]}},
                             {"co_contraction_torque_nm", b.co_contraction_torque},
                             {"net_torque_capacity_kept", b.capacity_kept}});
  }
  write_file_atomic(ctx.run.file("reflex_comparison.json"), out.dump(2) + "\n");
  ctx.run.write_metrics(metrics);

  // The leg's joints at the first scale, desired and both runs of member 0 (like figures 83-86).
  const auto& a = runs[0].trace;
  const auto& b = runs[members].trace;
  plot::MultiFigure fig;
  fig.title = fmt::format("{} joint angles without and with the tensioning reflex (collapse x{:g}; seed figures 83-86)", leg, runs[0].scale);
  fig.share_x = true;
  std::vector<std::string> header{"t [s]"};
  std::vector<std::vector<double>> columns{a.t};
  for (std::size_t j = 0; j < a.joint_names.size(); ++j) {
    if (std::find(joint_names.begin(), joint_names.end(), a.joint_names[j]) == joint_names.end()) continue;
    auto deg = [](std::vector<double> v) {
      for (auto& x : v) x *= kDeg;
      return v;
    };
    plot::Figure f;
    f.xlabel = "time [s]";
    f.ylabel = a.joint_names[j].substr(a.joint_names[j].find('.') + 1) + " [deg]";
    f.series = {{"desired", a.t, deg(a.q_des[j]), plot::Series::Line, 1}, {"without reflex", a.t, deg(a.q[j]), plot::Series::Line, 0},
                {"with reflex", b.t, deg(b.q[j]), plot::Series::Line, 2}};
    fig.panels.push_back(std::move(f));
    for (const auto& [label, col] : {std::pair{"desired", &a.q_des[j]}, std::pair{"without_reflex", &a.q[j]}, std::pair{"with_reflex", &b.q[j]}}) {
      header.push_back(fmt::format("{}_{} [deg]", a.joint_names[j], label));
      columns.push_back(deg(*col));
    }
  }
  plot::save_figure(fig, ctx.run.figures_dir() / ("reflex_joint_angles_" + leg), figure_formats(s.output));
  std::vector<const std::vector<double>*> cols;
  for (const auto& c : columns) cols.push_back(&c);
  record::write_columns_csv(ctx.run.file("reflex_joint_angles.csv"), header, cols);

  record::Report rep;
  rep.title = "Tensioning reflex: " + s.name;
  rep.summary = fmt::format(
      "Air walking run {} times from the same initial state: without and with the tensioning reflex at each collapse-force scale of the "
      "buckling model, {} member(s) per case (member k with the joint damping times 1 + k 1e-4: the walk is chaotic, so the cases are "
      "compared by their means). The reflex adds to each line the offline minimum pressure that keeps its muscles from being pushed shorter than "
      "their free length at the measured joint angle. Per-run numbers: reflex_comparison.json; the figure's data (member 0): "
      "reflex_joint_angles.csv.",
      runs.size(), members);
  rep.facts = {{"task", fmt::format("tensioning_reflex, {} air walking runs of {:g} s (metrics after {:g} s)", runs.size(), s.walking.duration.si,
                                    s.walking.settle.si)}};
  rep.metrics = metrics;
  rep.tables = {table, ratios, budget};
  rep.figures = {"figures/reflex_joint_angles_" + leg + ".png"};
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
