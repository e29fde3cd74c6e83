// The actuator test rig (seed section 5.2.2, figures 43 and 46): one muscle hangs from a frame
// with a mass on its end; at t = 0 the inlet valve is commanded open (the outlet stays closed)
// and the muscle fills from a regulator at each of several pressures, lifting the mass.
#include <fmt/format.h>

#include <cmath>

#include "plot/figure.h"
#include "tasks/figure_formats.h"
#include "tasks/pneumatic_setup.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

constexpr double kG = 9.80665;

struct RigRun {
  double supply_gauge = 0;
  std::vector<double> t, length_mm, p_kpa, h;
};

RigRun run_rig(const dsl::LoadedScenario& loaded, const pneumatics::MuscleType& type, double supply_gauge) {
  const auto& cfg = loaded.scenario.actuator_test_rig;
  const auto& pc = *loaded.scenario.robot.pneumatics;
  const auto kind = loaded.scenario.pneumatics.force_model;
  const pneumatics::FlowLaw law{pc.valves.flow_model, pc.valves.area_flow_coefficient.si, pc.valves.sonic_conductance.si, pc.valves.critical_ratio};
  const pneumatics::ValveTiming timing{pc.pwm_period.si, pc.valves.open_delay.si, pc.valves.close_delay.si};
  const double n = pc.polytropic_exponent, T = pc.temperature.si, atm = pc.atmosphere_absolute.si;
  const double ps = atm + supply_gauge;
  const double l0 = cfg.nominal_length.si, M = cfg.load.si, c = cfg.damping.si, dt = loaded.scenario.pneumatics.substep.si;
  // At rest the unpressurised muscle carries the mass on its stretch end stop.
  double h = type.stretch_stiffness > 0 ? -type.max_stretch - M * kG / type.stretch_stiffness : -type.max_stretch;
  double l = l0 * (1 - h), ldot = 0;
  pneumatics::Chamber ch{atm, 0, pneumatics::muscle_volume(type, l0, h) + type.fitting_volume};
  ch.m = ch.p * ch.v / (pneumatics::kGasConstantAir * T);
  pneumatics::ValveState inlet;
  RigRun r;
  r.supply_gauge = supply_gauge;
  const auto steps = static_cast<long>(std::ceil(cfg.duration.si / dt));
  const long every = std::max(1L, static_cast<long>(std::llround(cfg.sample.si / dt)));
  for (long i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (i % every == 0) {
      r.t.push_back(t);
      r.length_mm.push_back(l * 1e3);
      r.p_kpa.push_back((ch.p - atm) / 1e3);
      r.h.push_back(h);
    }
    pneumatics::update_valve(inlet, true, t, timing);
    const double v_new = pneumatics::muscle_volume(type, l0, h) + type.fitting_volume;
    double dm = 0;
    if (inlet.open) {
      const double p_vol = ch.p * std::pow(ch.v / v_new, n);
      const double tc = ch.p * ch.v / (ch.m * pneumatics::kGasConstantAir);
      dm = pneumatics::mass_flow(law, ps, T, p_vol, tc) * dt;
      const double eq = (ps - p_vol) * v_new / (n * pneumatics::kGasConstantAir * T);
      dm = eq >= 0 ? std::min(dm, eq) : std::max(dm, eq);
    }
    pneumatics::update_chamber(ch, v_new, dm, T, n);
    const double f = pneumatics::muscle_force(type, kind, ch.p - atm, h);
    // The mass hangs below: the length grows with gravity and shrinks with tension.
    const double lddot = kG - f / M - c / M * ldot;
    ldot += lddot * dt;
    l += ldot * dt;
    h = (l0 - l) / l0;
  }
  return r;
}

// Time at which a signal has covered `fraction` of its change from start to end.
double time_to_fraction(const std::vector<double>& t, const std::vector<double>& y, double fraction) {
  const double y0 = y.front(), y1 = y.back();
  for (std::size_t i = 0; i < y.size(); ++i)
    if (std::abs(y[i] - y0) >= fraction * std::abs(y1 - y0)) return t[i];
  return std::nan("");
}

}  // namespace

void validate_actuator_rig(const dsl::LoadedScenario& loaded) {
  const auto& cfg = loaded.scenario.actuator_test_rig;
  (void)scenario_muscle_type(loaded, "actuator_test_rig.muscle_type", cfg.muscle_type);
  if (cfg.supply_pressures_gauge.empty())
    throw InputError(source_of(loaded, "actuator_test_rig.supply_pressures_gauge"), "actuator_test_rig.supply_pressures_gauge", "no supply pressures to run");
}

bool run_actuator_rig(TaskContext& ctx) {
  const auto& loaded = ctx.loaded;
  const auto& cfg = loaded.scenario.actuator_test_rig;
  const auto type = scenario_muscle_type(loaded, "actuator_test_rig.muscle_type", cfg.muscle_type);
  std::vector<RigRun> runs;
  for (std::size_t i = 0; i < cfg.supply_pressures_gauge.size(); ++i) {
    ctx.progress.update("rig", i, cfg.supply_pressures_gauge.size());
    runs.push_back(run_rig(loaded, type, cfg.supply_pressures_gauge[i].si));
    if (ctx.stop) return false;
  }
  ctx.progress.finish();

  std::vector<std::string> header{"t [s]"};
  std::vector<const std::vector<double>*> cols{&runs[0].t};
  for (const auto& r : runs) {
    const double psi = r.supply_gauge / 6894.757293168361;
    header.push_back(fmt::format("length_{:g}psi [mm]", std::round(psi)));
    header.push_back(fmt::format("p_gauge_{:g}psi [kPa]", std::round(psi)));
    cols.push_back(&r.length_mm);
    cols.push_back(&r.p_kpa);
  }
  write_columns_csv(ctx.run.file("signals.csv"), header, cols);

  const auto formats = figure_formats(loaded.scenario.output);
  plot::Figure fl, fp;
  fl.title = fmt::format("Test rig: muscle length against time, {:g} lb load (like seed figure 46)", cfg.load.si / 0.45359237);
  fl.xlabel = "time [s]";
  fl.ylabel = "muscle length [mm]";
  fp.title = "Test rig: muscle pressure against time";
  fp.xlabel = "time [s]";
  fp.ylabel = "pressure [kPa gauge]";
  std::vector<record::Metric> metrics;
  for (const auto& r : runs) {
    const std::string lab = fmt::format("{:g} psi", std::round(r.supply_gauge / 6894.757293168361));
    fl.series.push_back({lab, r.t, r.length_mm});
    fp.series.push_back({lab, r.t, r.p_kpa});
    metrics.push_back({"final length at " + lab, r.length_mm.back(), "mm", ""});
    metrics.push_back({"final contraction at " + lab, 100 * r.h.back(), "%", ""});
    metrics.push_back({"shortening at " + lab, r.length_mm.front() - r.length_mm.back(), "mm", ""});
    metrics.push_back({"time to 10 % of the shortening at " + lab, 1e3 * time_to_fraction(r.t, r.length_mm, 0.1), "ms", ""});
    metrics.push_back({"time to 90 % of the shortening at " + lab, 1e3 * time_to_fraction(r.t, r.length_mm, 0.9), "ms",
                       "fast shortening, then a slow approach (fig. 46)"});
    metrics.push_back({"time to 90 % of the pressure at " + lab, 1e3 * time_to_fraction(r.t, r.p_kpa, 0.9), "ms", ""});
  }
  plot::save_figure(fl, ctx.run.figures_dir() / "rig_length", formats);
  plot::save_figure(fp, ctx.run.figures_dir() / "rig_pressure", formats);
  ctx.run.write_metrics(metrics);
  record::Report rep;
  rep.title = "Actuator test rig: " + loaded.scenario.name;
  rep.summary = fmt::format(
      "One {} muscle (rest length {:g} mm) lifting {:g} lb; inlet valve commanded open at t = 0 (opens after {:g} ms), outlet closed; "
      "ideal regulator at each pressure. Force model {}, valve flow {}, polytropic exponent {:g}, step {:g} ms. Signals: signals.csv.",
      type.name, cfg.nominal_length.si * 1e3, cfg.load.si / 0.45359237, loaded.scenario.robot.pneumatics->valves.open_delay.si * 1e3,
      dsl::enum_name(loaded.scenario.pneumatics.force_model), dsl::enum_name(loaded.scenario.robot.pneumatics->valves.flow_model),
      loaded.scenario.robot.pneumatics->polytropic_exponent, loaded.scenario.pneumatics.substep.si * 1e3);
  rep.metrics = metrics;
  rep.figures = {"figures/rig_length.png", "figures/rig_pressure.png"};
  ctx.run.write_report(rep);
  return true;
}

}  // namespace blaberus::tasks
