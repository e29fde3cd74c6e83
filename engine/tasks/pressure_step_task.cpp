// One pressure line's loop (control/pressure_loop.h, the settings of stance_control.pressure_loop)
// on a blocked chamber of the robot: a step up and a step down, each against the same chamber
// with the one valve that moves it the right way fully open (the valve-limited rise), and
// sinusoidal demands around the middle pressure for the tracking bandwidth. Every joint is
// clamped at the middle of its range; every other line holds its start pressure under its loop.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/tracking_response.h"
#include "assemble/control_period.h"
#include "assemble/controller_setup.h"
#include "assemble/scenario_pneumatics.h"
#include "plot/figure.h"
#include "record/columns_csv.h"
#include "seam/plant_layout.h"
#include "tasks/figure_formats.h"
#include "tasks/pressure_step_stand.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

constexpr double kPi = std::numbers::pi;
// The bound on the loop's step: rise no slower than 1.5 times the full valve's, overshoot at most 10 %.
constexpr double kMaxRiseRatio = 1.5, kMaxOvershoot = 10.0;

int line_of(const dsl::LoadedScenario& loaded, const pneumatics::PneumaticModel& pm) {
  const auto& name = loaded.scenario.pressure_step.line;
  for (int l = 0; l < pm.line_count(); ++l)
    if (pm.lines[static_cast<std::size_t>(l)].name == name) return l;
  throw InputError(dsl::source_of(loaded, "pressure_step.line"), "pressure_step.line", "no pressure line named '" + name + "'",
                   "lines are named leg.joint.flexor or leg.joint.extensor, e.g. RF.cf.flexor");
}

seam::Ticks control_ticks(const dsl::LoadedScenario& loaded) {
  const auto& s = loaded.scenario;
  return assemble::control_period_ticks(loaded, "pressure_step.control_rate", s.pressure_step.control_rate.si, "pneumatics.substep",
                                        s.pneumatics.substep.si, "e.g. 1 kHz with pneumatics.substep 0.5 ms or 0.1 ms");
}

std::vector<double> sorted_frequencies(const dsl::PressureStepConfig& cfg) {
  std::vector<double> f;
  for (const auto& q : cfg.frequencies) f.push_back(q.si);
  std::sort(f.begin(), f.end());
  return f;
}

double supply_gauge(const pneumatics::PneumaticModel& pm) { return pm.supply.regulator_absolute - pm.atmosphere; }

control::PressureLoopSettings loop_settings(const dsl::Scenario& s) {
  return assemble::pressure_loop_settings(s.stance_control.pressure_loop, s.pneumatics.valve_model == dsl::ValveModelKind::Switching);
}

BlockedLineStand stand_for(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel& pm, int line) {
  const auto& s = loaded.scenario;
  BlockedLineStand st;
  st.pm = &pm;
  st.layout = seam::layout_of(model);
  st.pneumatic = assemble::scenario_pneumatic_options(s);
  st.loop = loop_settings(s);
  st.line = line;
  st.control_ticks = control_ticks(loaded);
  for (const auto& j : pm.joints) st.q.push_back(0.5 * (j.rom_min + j.rom_max));
  st.others_gauge = s.pressure_step.from.si;
  return st;
}

LineDrive step_drive(const dsl::PressureStepConfig& cfg, bool up, bool full_valve) {
  const double a = up ? cfg.from.si : cfg.to.si, b = up ? cfg.to.si : cfg.from.si, t_step = cfg.step_time.si;
  LineDrive d;
  d.name = fmt::format("step_{}_{}", up ? "up" : "down", full_valve ? "full_valve" : "loop");
  d.duration = cfg.duration.si;
  d.start_gauge = a;
  d.demand = [a, b, t_step](double t) { return PressureDemand{t < t_step ? a : b, 0.0}; };
  if (full_valve) {
    d.full_valve = up ? 0 : 1;  // the inlet fills, the outlet vents
    d.full_from = t_step;
  }
  return d;
}

LineDrive sine_drive(const dsl::PressureStepConfig& cfg, double f) {
  const double mid = 0.5 * (cfg.from.si + cfg.to.si), amp = cfg.amplitude.si, w = 2 * kPi * f;
  LineDrive d;
  d.name = fmt::format("sine_{:g}Hz", f);
  d.duration = (1.0 + cfg.periods) / f;
  d.start_gauge = mid;
  d.demand = [mid, amp, w](double t) { return PressureDemand{mid + amp * std::sin(w * t), amp * w * std::cos(w * t)}; };
  return d;
}

std::vector<double> kpa(std::vector<double> v) {
  for (auto& x : v) x /= 1e3;
  return v;
}

struct StepPair {
  bool up = true;
  LineRun full, loop;
  analysis::StepResponse full_m, loop_m;
  double ratio = NAN;
  bool pass = false;
};

StepPair measure(const dsl::PressureStepConfig& cfg, bool up, LineRun full, LineRun loop) {
  StepPair p{up, std::move(full), std::move(loop), {}, {}, NAN, false};
  const double a = (up ? cfg.from.si : cfg.to.si) / 1e3, b = (up ? cfg.to.si : cfg.from.si) / 1e3;
  p.full_m = analysis::step_response(p.full.t, kpa(p.full.pressure), cfg.step_time.si, a, b);
  p.loop_m = analysis::step_response(p.loop.t, kpa(p.loop.pressure), cfg.step_time.si, a, b);
  p.ratio = p.loop_m.rise / p.full_m.rise;
  p.pass = p.full_m.reached && p.loop_m.reached && p.ratio <= kMaxRiseRatio && p.loop_m.overshoot <= kMaxOvershoot;
  return p;
}

// A metric that may be NaN says why.
record::Metric metric(std::string name, double value, std::string unit, std::string why_nan) {
  record::Metric m{std::move(name), value, std::move(unit), "", ""};
  if (!std::isfinite(value)) m.why = std::move(why_nan);
  return m;
}

void step_metrics(const StepPair& p, std::vector<record::Metric>& out) {
  const std::string w = p.up ? "step up" : "step down";
  const std::string never = "never reached 90 % of the step in the run";
  for (const auto& [who, m] : {std::pair{"full valve", &p.full_m}, std::pair{"loop", &p.loop_m}}) {
    out.push_back(metric(fmt::format("{}: delay to 10 %, {}", w, who), m->delay * 1e3, "ms", never));
    out.push_back(metric(fmt::format("{}: rise time 10-90 %, {}", w, who), m->rise * 1e3, "ms", never));
    out.push_back(metric(fmt::format("{}: overshoot, {}", w, who), m->overshoot, "%", ""));
    out.push_back(metric(fmt::format("{}: final error, {}", w, who), m->final_error, "kPa", "no samples after the step"));
  }
  out.push_back(metric(w + ": rise ratio loop / full valve", p.ratio, "", "a run never reached 90 % of the step"));
  out.push_back({w + ": within the bound (rise ratio <= 1.5, overshoot <= 10 %)", p.pass ? 1.0 : 0.0, "", "", ""});
}

std::string cell(double v, const char* fmtstr) { return std::isfinite(v) ? fmt::format(fmt::runtime(fmtstr), v) : "n/a"; }

}  // namespace

void validate_pressure_step(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto pm = assemble::scenario_pneumatics(loaded, model, false);
  (void)line_of(loaded, pm);
  const auto& cfg = loaded.scenario.pressure_step;
  const auto where = [&](const char* key) { return dsl::source_of(loaded, key); };
  const double supply = supply_gauge(pm);
  for (const auto& [key, p] : {std::pair{"pressure_step.from", cfg.from.si}, std::pair{"pressure_step.to", cfg.to.si}})
    if (p > supply)
      throw InputError(where(key), key, fmt::format("{:g} kPa is above the supply's regulator pressure ({:g} kPa gauge): the line cannot reach it", p / 1e3, supply / 1e3));
  if (cfg.from.si == cfg.to.si) throw InputError(where("pressure_step.to"), "pressure_step.to", "the step has zero size (to equals from)");
  if (cfg.step_time.si >= cfg.duration.si)
    throw InputError(where("pressure_step.step_time"), "pressure_step.step_time", "the step comes after the end of the run (pressure_step.duration)");
  const double rate = cfg.control_rate.si;
  (void)control_ticks(loaded);
  const double mid = 0.5 * (cfg.from.si + cfg.to.si), amp = cfg.amplitude.si;
  if (mid - amp < 0 || mid + amp > supply)
    throw InputError(where("pressure_step.amplitude"), "pressure_step.amplitude",
                     fmt::format("{:g} +- {:g} kPa leaves 0..{:g} kPa gauge (atmosphere .. the supply)", mid / 1e3, amp / 1e3, supply / 1e3),
                     "a smaller amplitude, or from and to further inside that range");
  const auto f = sorted_frequencies(cfg);
  if (f.empty()) throw InputError(where("pressure_step.frequencies"), "pressure_step.frequencies", "no frequency to measure the bandwidth at", "e.g. [1 Hz, 2 Hz, 5 Hz, 10 Hz, 20 Hz]");
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i > 0 && f[i] == f[i - 1])
      throw InputError(where("pressure_step.frequencies"), "pressure_step.frequencies", fmt::format("{:g} Hz is listed twice", f[i]));
    if (f[i] >= 0.5 * rate)
      throw InputError(where("pressure_step.frequencies"), "pressure_step.frequencies",
                       fmt::format("{:g} Hz is not below half the control rate ({:g} Hz)", f[i], rate));
    if ((1.0 + cfg.periods) / f[i] > 60.0)
      throw InputError(where("pressure_step.frequencies"), "pressure_step.frequencies",
                       fmt::format("at {:g} Hz the run would last {:g} s (one settling period and {} fitted); at most 60 s", f[i], (1.0 + cfg.periods) / f[i], cfg.periods));
  }
}

bool run_pressure_step(TaskContext& ctx) {
  const auto& loaded = ctx.loaded;
  const auto& s = loaded.scenario;
  const auto& cfg = s.pressure_step;
  const auto pm = assemble::scenario_pneumatics(loaded, ctx.model, true);
  const int line = line_of(loaded, pm);
  const auto stand = stand_for(loaded, ctx.model, pm, line);
  const auto freqs = sorted_frequencies(cfg);
  const std::size_t total = 4 + freqs.size();
  std::vector<LineRun> runs;
  const auto run = [&](const LineDrive& d) {
    ctx.progress.update("pressure step", runs.size(), total);
    runs.push_back(run_blocked_line(stand, d, &ctx.stop));
    return !runs.back().interrupted && !ctx.stop;
  };
  for (const bool up : {true, false})
    for (const bool full : {true, false})
      if (!run(step_drive(cfg, up, full))) return false;
  for (double f : freqs)
    if (!run(sine_drive(cfg, f))) return false;
  ctx.progress.finish();

  const StepPair up = measure(cfg, true, runs[0], runs[1]), down = measure(cfg, false, runs[2], runs[3]);
  std::vector<analysis::FrequencyPoint> points;
  for (std::size_t i = 0; i < freqs.size(); ++i) {
    const auto& r = runs[4 + i];
    points.push_back(analysis::frequency_point(r.t, r.demand, r.pressure, freqs[i], 1.0 / freqs[i], (1.0 + cfg.periods) / freqs[i]));
  }
  const auto bw = analysis::minus_3db(points);

  // signals.csv: every run on the control ticks from 0 (the longest run's), NaN after a run ends.
  std::size_t rows = 0;
  for (const auto& r : runs) rows = std::max(rows, r.t.size());
  const LineRun& longest = *std::max_element(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.t.size() < b.t.size(); });
  std::vector<std::string> header{"t [s]"};
  std::vector<std::vector<double>> columns{longest.t};
  for (const auto& r : runs) {
    for (const auto& [what, v] : {std::pair{"demand", &r.demand}, std::pair{"p", &r.pressure}}) {
      header.push_back(fmt::format("{}_{} [kPa gauge]", what, r.name));
      auto c = kpa(*v);
      c.resize(rows, NAN);
      columns.push_back(std::move(c));
    }
  }
  std::vector<const std::vector<double>*> cols;
  for (const auto& c : columns) cols.push_back(&c);
  record::write_columns_csv(ctx.run.file("signals.csv"), header, cols);

  const auto formats = figure_formats(s.output);
  const std::string& name = pm.lines[static_cast<std::size_t>(line)].name;
  const double span = std::abs(cfg.to.si - cfg.from.si) / 1e3, lo = std::min(cfg.from.si, cfg.to.si) / 1e3, hi = std::max(cfg.from.si, cfg.to.si) / 1e3;
  plot::MultiFigure fs;
  fs.title = fmt::format("Line {}: pressure steps under its loop against the full valve", name);
  fs.share_x = true;
  for (const auto* p : {&up, &down}) {
    plot::Figure f;
    f.xlabel = "time [s]";
    f.ylabel = fmt::format("step {} [kPa gauge]", p->up ? "up" : "down");
    f.series = {{"demand", p->loop.t, kpa(p->loop.demand), plot::Series::Line, 6, 1.5},
                {"full valve", p->full.t, kpa(p->full.pressure), plot::Series::Line, 1},
                {"loop", p->loop.t, kpa(p->loop.pressure), plot::Series::Line, 0}};
    f.xlim = std::pair{std::max(0.0, cfg.step_time.si - 0.02), std::min(cfg.duration.si, cfg.step_time.si + 0.1)};
    f.ylim = std::pair{lo - 0.3 * span, hi + 0.3 * span};
    fs.panels.push_back(std::move(f));
  }
  plot::save_figure(fs, ctx.run.figures_dir() / "pressure_step_response", formats);

  plot::MultiFigure fb;
  fb.title = fmt::format("Line {}: tracking {:g} kPa sines around {:g} kPa gauge", name, cfg.amplitude.si / 1e3, 0.5 * (lo + hi));
  fb.share_x = true;
  std::vector<double> f_hz, db, lag, minus3;
  for (const auto& p : points) {
    f_hz.push_back(p.frequency);
    db.push_back(analysis::decibels(p.ratio));
    lag.push_back(p.phase_lag * 180 / kPi);
    minus3.push_back(-3.0);
  }
  plot::Figure fa;
  fa.xlabel = "frequency [Hz]";
  fa.ylabel = "amplitude ratio [dB]";
  fa.series = {{"measured / demand", f_hz, db, plot::Series::LinePoints, 0}, {"-3 dB", f_hz, minus3, plot::Series::Line, 6, 1.0}};
  plot::Figure fp;
  fp.xlabel = "frequency [Hz]";
  fp.ylabel = "phase lag [deg]";
  fp.series = {{"measured / demand", f_hz, lag, plot::Series::LinePoints, 0}};
  fb.panels = {fa, fp};
  plot::save_figure(fb, ctx.run.figures_dir() / "pressure_tracking_bode", formats);

  std::vector<record::Metric> metrics;
  step_metrics(up, metrics);
  step_metrics(down, metrics);
  for (const auto& p : points) {
    metrics.push_back({fmt::format("amplitude ratio at {:g} Hz", p.frequency), p.ratio, "", "", ""});
    metrics.push_back({fmt::format("phase lag at {:g} Hz", p.frequency), p.phase_lag * 180 / kPi, "deg", "", ""});
  }
  std::string bw_why;
  if (bw.where == analysis::Bandwidth::Where::AboveHighest) bw_why = fmt::format("above the highest frequency tried ({:g} Hz)", freqs.back());
  if (bw.where == analysis::Bandwidth::Where::BelowLowest) bw_why = fmt::format("below the lowest frequency tried ({:g} Hz)", freqs.front());
  metrics.push_back(metric("-3 dB frequency", bw.where == analysis::Bandwidth::Where::Found ? bw.frequency : NAN, "Hz", bw_why));
  std::uint64_t conflicts = 0, both = 0;
  for (const auto& r : runs) {
    conflicts += r.interlock_conflicts;
    both += r.both_commanded ? 1 : 0;
  }
  metrics.push_back({"interlock conflicts, all runs", static_cast<double>(conflicts), "", "", ""});
  metrics.push_back({"runs that commanded the line's inlet and outlet together", static_cast<double>(both), "", "", ""});
  ctx.run.write_metrics(metrics);

  record::Table steps;
  steps.title = "Steps";
  steps.header = {"run", "delay to 10 % [ms]", "rise 10-90 % [ms]", "overshoot [%]", "final error [kPa]"};
  for (const auto* p : {&up, &down})
    for (const auto& [who, m] : {std::pair{"full valve", &p->full_m}, std::pair{"loop", &p->loop_m}})
      steps.rows.push_back({fmt::format("step {}, {}", p->up ? "up" : "down", who), cell(m->delay * 1e3, "{:.1f}"), cell(m->rise * 1e3, "{:.1f}"),
                            cell(m->overshoot, "{:.1f}"), cell(m->final_error, "{:.2f}")});
  steps.note = fmt::format(
      "Rise ratio loop / full valve: up {} ({}), down {} ({}); the bound is <= {:g} with overshoot <= {:g} %. The full valve is never closed: it "
      "runs on towards the supply (up) or the atmosphere (down), so its overshoot and final error only say where it was at the end.",
      cell(up.ratio, "{:.2f}"), up.pass ? "within" : "NOT within", cell(down.ratio, "{:.2f}"), down.pass ? "within" : "NOT within", kMaxRiseRatio, kMaxOvershoot);
  record::Table track;
  track.title = "Tracking";
  track.header = {"frequency [Hz]", "amplitude ratio", "amplitude ratio [dB]", "phase lag [deg]"};
  for (const auto& p : points)
    track.rows.push_back({fmt::format("{:g}", p.frequency), cell(p.ratio, "{:.3f}"), cell(analysis::decibels(p.ratio), "{:.2f}"), cell(p.phase_lag * 180 / kPi, "{:.1f}")});
  track.note = bw.where == analysis::Bandwidth::Where::Found ? fmt::format("-3 dB at {:.1f} Hz (interpolated in log frequency).", bw.frequency)
                                                             : "-3 dB: " + bw_why + ".";

  const auto& ls = stand.loop;
  record::Report rep;
  rep.title = "Pressure step: " + s.name;
  rep.summary = fmt::format(
      "Line {} on a blocked chamber (every joint clamped at the middle of its range), its pressure loop at {:g} Hz: a step {:g} -> {:g} kPa gauge at "
      "t = {:g} s and back, each against the same chamber with the one valve that moves it that way held fully open from the step (the "
      "valve-limited rise); then {:g} kPa sines around {:g} kPa at each frequency, fitted over {} whole periods after one settling period. Every "
      "other line holds {:g} kPa under its own loop. Signals: signals.csv (every run's demand and pressure; NaN after a shorter run ends).",
      name, cfg.control_rate.si, cfg.from.si / 1e3, cfg.to.si / 1e3, cfg.step_time.si, cfg.amplitude.si / 1e3, 0.5 * (lo + hi), cfg.periods, cfg.from.si / 1e3);
  rep.facts = {{"valves", fmt::format("{}, substep {:g} ms, PWM period {:g} ms, open/close delay {:g}/{:g} ms", dsl::enum_name(s.pneumatics.valve_model),
                                      s.pneumatics.substep.si * 1e3, pm.timing.period * 1e3, pm.timing.open_delay * 1e3, pm.timing.close_delay * 1e3)},
               {"supply", fmt::format("{}, {:g} kPa gauge", dsl::enum_name(pm.supply.kind), supply_gauge(pm) / 1e3)},
               {"pressure loop", fmt::format("time constant {:g} ms, feedback {:g} per {:g} kPa, deadband {:g} kPa, lead {:g} ms, minimum pulse {}",
                                             ls.time_constant * 1e3, ls.feedback, ls.band / 1e3, ls.deadband / 1e3,
                                             (ls.lead < 0 ? pm.timing.close_delay : ls.lead) * 1e3, ls.minimum_pulse ? "on" : "off")}};
  rep.metrics = metrics;
  rep.tables = {steps, track};
  rep.figures = {"figures/pressure_step_response.png", "figures/pressure_tracking_bode.png"};
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
