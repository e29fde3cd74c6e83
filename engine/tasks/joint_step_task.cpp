// One joint driven by its antagonistic pair, a step in desired angle, run twice: without and
// with the tensioning reflex (seed section 8.5.3, figures 83-84). The joint is a rigid body of
// the given inertia about its axis with viscous damping and its ROM as hard stops; every other
// joint stands still at the middle of its range.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <numbers>

#include "control/joint_control.h"
#include "seam/run_loop.h"
#include "sim/joint_rig_plant.h"
#include "record/event_log.h"
#include "plot/figure.h"
#include "tasks/figure_formats.h"
#include "assemble/control_period.h"
#include "assemble/scenario_pneumatics.h"
#include "record/columns_csv.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct StepRun {
  bool reflex = false;
  std::vector<double> t, q_des, q, p_flex, p_ext, tau;
  std::uint64_t conflicts = 0;
  std::vector<pneumatics::InterlockEvent> interlock_log;
};

// Substeps per sample: 1 ms, as the seed's step figures, to the nearest whole substep.
seam::Ticks sample_ticks(double substep) { return std::max<seam::Ticks>(1, std::llround(1e-3 / substep)); }

// Substeps per control period; InputError at joint_step.control_rate when not whole.
seam::Ticks control_ticks(const dsl::LoadedScenario& loaded) {
  const auto& s = loaded.scenario;
  return assemble::control_period_ticks(loaded, "joint_step.control_rate", s.joint_step.control_rate.si, "pneumatics.substep",
                                        s.pneumatics.substep.si, "e.g. control 100 Hz with pneumatics.substep 0.5 ms");
}

int joint_of(const dsl::LoadedScenario& loaded, const pneumatics::PneumaticModel& pm) {
  const auto& name = loaded.scenario.joint_step.joint;
  for (int j = 0; j < pm.joint_count(); ++j)
    if (pm.joints[static_cast<std::size_t>(j)].name == name) return j;
  throw InputError(dsl::source_of(loaded, "joint_step.joint"), "joint_step.joint", "no joint named '" + name + "'", "joints are named leg.joint, e.g. RF.cf");
}

// The step on the joint test stand: the loop ticks at the sampling interval (1 ms, or the
// nearest whole number of substeps, as the seed's figures), the controller acts at its own
// control rate and holds its duties in between.
StepRun run_step(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel& pm, int joint, bool reflex) {
  const auto& cfg = loaded.scenario.joint_step;
  const auto ctl = control::make_controller(loaded.scenario.joint_control, reflex, pm, &loaded.sources);
  const std::size_t nj = pm.joints.size(), j = static_cast<std::size_t>(joint);
  sim::JointRigOptions o;
  o.joint = joint;
  o.inertia = cfg.inertia.si;
  o.damping = cfg.damping.si;
  o.load = cfg.load.si;
  o.pneumatic = assemble::scenario_pneumatic_options(loaded.scenario);
  o.initial_q.resize(nj);
  for (std::size_t i = 0; i < nj; ++i) o.initial_q[i] = 0.5 * (pm.joints[i].rom_min + pm.joints[i].rom_max);
  o.initial_q[j] = cfg.from.si;
  // With the reflex the lines have been held at their minimum pressure before the run starts;
  // without it they start at ambient.
  if (reflex)
    for (const auto& l : pm.lines) o.initial_gauge.push_back(l.reflex_pressure_at(o.initial_q[static_cast<std::size_t>(l.joint)]));
  std::vector<control::JointDemand> demand(nj);
  for (std::size_t i = 0; i < nj; ++i) demand[i].angle = o.initial_q[i];
  sim::JointRigPlant plant(pm, seam::layout_of(model), o);
  seam::check_compatible(control::joint_control_needs(ctl, plant.layout()), plant.interfaces());

  const seam::Ticks sample = sample_ticks(o.pneumatic.substep), control_period = control_ticks(loaded);
  const seam::Ticks loop_period = std::gcd(sample, control_period);
  // Demands on the substep grid (ticks x substep), the stand's own time.
  const auto demand_at = [&](seam::Ticks t) { return plant.seconds_at(t) < cfg.step_time.si ? cfg.from.si : cfg.to.si; };
  std::vector<control::JointFeedback> fb(nj);
  control::VelocityEstimator rates(static_cast<int>(nj), ctl.velocity_cutoff);
  std::vector<double> duties(4 * nj, 0.0);
  const auto controller = [&](const seam::Sensors& sensors, seam::Commands& cmd) {
    const seam::Ticks t = sensors.time.ticks;
    if (t % control_period != 0) return;  // hold the last duties
    demand[j].angle = demand_at(t);
    control::feedback_from_sensors(sensors, pm, rates, fb);
    control::compute_duties(pm, ctl, demand, fb, duties);
    for (std::size_t i = 0; i < nj; ++i)
      cmd.set_duties(static_cast<int>(i), {duties[4 * i], duties[4 * i + 1], duties[4 * i + 2], duties[4 * i + 3]});
  };
  StepRun r;
  r.reflex = reflex;
  const auto observe = [&](const seam::StepView& v) {
    const seam::Ticks t = v.time.ticks;
    if (t % sample != 0) return;
    r.t.push_back(plant.seconds_at(t));
    r.q_des.push_back(demand_at(t) * kDeg);
    r.q.push_back(plant.angle() * kDeg);
    r.p_flex.push_back(pneumatics::line_gauge_pressure(pm, plant.pneumatic_state(), static_cast<int>(2 * j)) / 1e3);
    r.p_ext.push_back(pneumatics::line_gauge_pressure(pm, plant.pneumatic_state(), static_cast<int>(2 * j + 1)) / 1e3);
    r.tau.push_back(plant.pneumatic_torque());
  };
  seam::RunLoop loop(plant, plant.clock().rate_from_ticks("sampling interval", loop_period));
  seam::RunOptions ro;
  // Samples at 0, dt, ..., the first substep at or after the duration, inclusive.
  ro.duration = static_cast<seam::Ticks>(std::ceil(cfg.duration.si / o.pneumatic.substep)) + 1;
  const auto result = loop.run(ro, controller, observe);
  if (!result.ok()) throw RunError("the joint test stand stopped: " + result.summary());
  r.conflicts = plant.pneumatic_state().interlock_conflicts;
  r.interlock_log = plant.pneumatic_state().interlock_log;
  return r;
}

struct StepMetrics {
  double delay = NAN, rise = NAN, overshoot = NAN, final_error = NAN, mean_abs_error = NAN;
};

// Delay and rise are measured from where the joint is at the step (a reflex-loaded joint need
// not sit exactly at the old demand).
StepMetrics step_metrics(const StepRun& r, double t_step, double to) {
  StepMetrics m;
  double from = r.q.front();
  for (std::size_t i = 0; i < r.t.size() && r.t[i] <= t_step; ++i) from = r.q[i];
  const double span = to - from;
  double t10 = NAN, t90 = NAN, peak = 0, sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < t_step) continue;
    const double frac = (r.q[i] - from) / span;
    if (std::isnan(t10) && frac >= 0.1) t10 = r.t[i];
    if (std::isnan(t90) && frac >= 0.9) t90 = r.t[i];
    peak = std::max(peak, frac);
    sum += std::abs(r.q[i] - r.q_des[i]);
    ++n;
  }
  m.delay = (t10 - t_step) * 1e3;
  m.rise = (t90 - t10) * 1e3;
  m.overshoot = 100 * std::max(0.0, peak - 1.0);
  m.mean_abs_error = n ? sum / static_cast<double>(n) : NAN;
  const std::size_t tail = std::max<std::size_t>(1, r.t.size() / 10);
  double e = 0;
  for (std::size_t i = r.t.size() - tail; i < r.t.size(); ++i) e += r.q_des[i] - r.q[i];
  m.final_error = e / static_cast<double>(tail);
  return m;
}

}  // namespace

void validate_joint_step(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto pm = assemble::scenario_pneumatics(loaded, model, false);
  const int j = joint_of(loaded, pm);
  (void)control::make_controller(loaded.scenario.joint_control, true, pm, &loaded.sources);
  if (loaded.scenario.joint_control.kind == dsl::JointControlKind::Torque || loaded.scenario.joint_control.kind == dsl::JointControlKind::StanceForce)
    throw InputError(dsl::source_of(loaded, "joint_control.kind"), "joint_control.kind",
                     std::string("joint_step steps a desired angle with the seed's duty controllers; ") + dsl::enum_name(loaded.scenario.joint_control.kind) +
                         " is not one", "use p or pd");
  const auto& cfg = loaded.scenario.joint_step;
  const auto& act = pm.joints[static_cast<std::size_t>(j)];
  for (const auto& [key, a] : {std::pair{"joint_step.from", cfg.from.si}, std::pair{"joint_step.to", cfg.to.si}})
    if (a < act.rom_min - 1e-9 || a > act.rom_max + 1e-9)
      throw InputError(dsl::source_of(loaded, key), key, fmt::format("{:.2f} deg is outside the ROM of {} ({:.2f}..{:.2f} deg)", a * kDeg, act.name, act.rom_min * kDeg, act.rom_max * kDeg));
  if (cfg.from.si == cfg.to.si) throw InputError(dsl::source_of(loaded, "joint_step.to"), "joint_step.to", "the step has zero size");
  if (cfg.step_time.si >= cfg.duration.si)
    throw InputError(dsl::source_of(loaded, "joint_step.step_time"), "joint_step.step_time", "the step comes after the end of the run");
  (void)control_ticks(loaded);
}

bool run_joint_step(TaskContext& ctx) {
  const auto& loaded = ctx.loaded;
  const auto& cfg = loaded.scenario.joint_step;
  const auto pm = assemble::scenario_pneumatics(loaded, ctx.model, true);
  const int j = joint_of(loaded, pm);
  std::vector<StepRun> runs;
  for (const bool reflex : {false, true}) {
    ctx.progress.update("joint step", runs.size(), 2);
    runs.push_back(run_step(loaded, ctx.model, pm, j, reflex));
    if (ctx.stop) return false;
  }
  ctx.progress.finish();
  // Interlock conflicts (a request to open a line's inlet and outlet together) as run events.
  record::EventLog events(ctx.run.file("events.jsonl"));
  for (const auto& r : runs)
    for (const auto& e : r.interlock_log)
      events.append(e.t, "interlock_conflict", {{"run", r.reflex ? "with reflex" : "without reflex"}, {"line", pm.lines[static_cast<std::size_t>(e.line)].name}});
  events.close();
  const auto& a = runs[0];
  const auto& b = runs[1];
  record::write_columns_csv(ctx.run.file("signals.csv"),
                    {"t [s]", "q_desired [deg]", "q_no_reflex [deg]", "q_reflex [deg]", "p_flexor_no_reflex [kPa gauge]", "p_extensor_no_reflex [kPa gauge]",
                     "p_flexor_reflex [kPa gauge]", "p_extensor_reflex [kPa gauge]", "tau_no_reflex [N*m]", "tau_reflex [N*m]"},
                    {&a.t, &a.q_des, &a.q, &b.q, &a.p_flex, &a.p_ext, &b.p_flex, &b.p_ext, &a.tau, &b.tau});
  const auto formats = figure_formats(loaded.scenario.output);
  const auto& act = pm.joints[static_cast<std::size_t>(j)];
  plot::Figure fq;
  fq.title = fmt::format("Joint {}: step in desired angle, without and with the tensioning reflex (like seed figure 83)", act.name);
  fq.xlabel = "time [s]";
  fq.ylabel = "joint angle [deg]";
  fq.series = {{"desired", a.t, a.q_des}, {"without reflex", a.t, a.q}, {"with reflex", b.t, b.q}};
  plot::save_figure(fq, ctx.run.figures_dir() / "joint_step_angle", formats);
  plot::Figure fp;
  fp.title = fmt::format("Joint {}: line pressures", act.name);
  fp.xlabel = "time [s]";
  fp.ylabel = "pressure [kPa gauge]";
  fp.series = {{"flexor, without reflex", a.t, a.p_flex}, {"extensor, without reflex", a.t, a.p_ext},
               {"flexor, with reflex", b.t, b.p_flex}, {"extensor, with reflex", b.t, b.p_ext}};
  plot::save_figure(fp, ctx.run.figures_dir() / "joint_step_pressure", formats);

  std::vector<record::Metric> metrics;
  for (const auto& r : runs) {
    const auto m = step_metrics(r, cfg.step_time.si, cfg.to.si * kDeg);
    const std::string w = r.reflex ? "with reflex" : "without reflex";
    metrics.push_back({"delay to 10 % of the step, " + w, m.delay, "ms", r.reflex ? "shorter with the reflex (fig. 83)" : ""});
    metrics.push_back({"rise time 10-90 %, " + w, m.rise, "ms", ""});
    metrics.push_back({"overshoot, " + w, m.overshoot, "%", ""});
    metrics.push_back({"final error, " + w, m.final_error, "deg", ""});
    metrics.push_back({"mean absolute error after the step, " + w, m.mean_abs_error, "deg", r.reflex ? "smaller with the reflex (fig. 84)" : ""});
    metrics.push_back({"interlock conflicts, " + w, static_cast<double>(r.conflicts), "", ""});
  }
  for (const auto& [where, q] : {std::pair{"start", cfg.from.si}, std::pair{"end", cfg.to.si}}) {
    const auto p_min = control::reflex_minimums(pm, j, q);
    metrics.push_back({fmt::format("reflex pressure at the {}, flexor", where), p_min[0] / 1e3, "kPa gauge", ""});
    metrics.push_back({fmt::format("reflex pressure at the {}, extensor", where), p_min[1] / 1e3, "kPa gauge", ""});
  }
  ctx.run.write_metrics(metrics);
  record::Report rep;
  rep.title = "Joint step: " + loaded.scenario.name;
  std::string warn;
  for (const auto& w : pm.reach_warnings) warn += "\n\nwarning: " + w;
  rep.summary = fmt::format(
      "Joint {} steps from {:g} to {:g} deg at t = {:g} s; {} control at {:g} Hz, force model {}, valve model {}, supply {}, step {:g} ms. "
      "Inertia {:g} kg m^2, damping {:g} N m s/rad, load {:g} N m. Without the reflex the lines start at ambient pressure, with it at their reflex pressure. Signals: signals.csv; interlock conflicts: events.jsonl.{}",
      act.name, cfg.from.si * kDeg, cfg.to.si * kDeg, cfg.step_time.si, dsl::enum_name(loaded.scenario.joint_control.kind), cfg.control_rate.si,
      dsl::enum_name(loaded.scenario.pneumatics.force_model), dsl::enum_name(loaded.scenario.pneumatics.valve_model), dsl::enum_name(pm.supply.kind),
      loaded.scenario.pneumatics.substep.si * 1e3, cfg.inertia.si, cfg.damping.si, cfg.load.si, warn);
  rep.metrics = metrics;
  rep.figures = {"figures/joint_step_angle.png", "figures/joint_step_pressure.png"};
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
