// The actuator test rig (seed section 5.2.2, figures 43 and 46): one muscle hangs from a frame
// with a mass on its end; at t = 0 the inlet valve is commanded open (the outlet stays closed)
// and the muscle fills from a regulator at each of several pressures, lifting the mass.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "plot/figure.h"
#include "seam/run_loop.h"
#include "sim/muscle_rig_plant.h"
#include "tasks/figure_formats.h"
#include "assemble/scenario_pneumatics.h"
#include "record/columns_csv.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

struct RigRun {
  double supply_gauge = 0;
  std::vector<double> t, length_mm, p_kpa, h;
};

// One supply pressure on the rig: the inlet commanded fully open from t = 0 (the outlet closed),
// sampled every actuator_test_rig.sample.
RigRun run_rig(const dsl::LoadedScenario& loaded, const pneumatics::MuscleType& type, double supply_gauge) {
  const auto& cfg = loaded.scenario.actuator_test_rig;
  const auto& pc = *loaded.scenario.robot.pneumatics;
  sim::MuscleRigOptions o;
  o.muscle = type;
  o.rest_length = cfg.nominal_length.si;
  o.force_model = loaded.scenario.pneumatics.force_model;
  o.gas = {{pc.valves.flow_model, pc.valves.area_flow_coefficient.si, pc.valves.sonic_conductance.si, pc.valves.critical_ratio},
           pc.temperature.si, pc.atmosphere_absolute.si, pc.polytropic_exponent};
  o.timing = {pc.pwm_period.si, pc.valves.open_delay.si, pc.valves.close_delay.si};
  o.supply_absolute = pc.atmosphere_absolute.si + supply_gauge;
  o.load = cfg.load.si;
  o.damping = cfg.damping.si;
  o.substep = loaded.scenario.pneumatics.substep.si;
  sim::MuscleRigPlant rig(o);
  RigRun r;
  r.supply_gauge = supply_gauge;
  const auto every = std::max<seam::Ticks>(1, std::llround(cfg.sample.si / o.substep));
  const auto open_inlet = [](const seam::Sensors&, seam::Commands& cmd) { cmd.set_duties(0, {1.0, 0.0, 0.0, 0.0}); };
  const auto sample = [&](const seam::StepView& v) {
    r.t.push_back(rig.seconds_at(v.time.ticks));
    r.length_mm.push_back(rig.length() * 1e3);
    r.p_kpa.push_back(rig.gauge_pressure() / 1e3);
    r.h.push_back(rig.contraction());
  };
  seam::RunLoop loop(rig, rig.clock().rate_from_ticks("actuator_test_rig.sample", every));
  seam::RunOptions ro;
  // Samples up to the first substep at or after the duration, inclusive.
  ro.duration = static_cast<seam::Ticks>(std::ceil(cfg.duration.si / o.substep)) + 1;
  const auto result = loop.run(ro, open_inlet, sample);
  if (!result.ok()) throw RunError("the actuator test rig stopped: " + result.summary());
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

void validate_actuator_rig(const dsl::LoadedScenario& loaded, const model::Model&) {
  const auto& cfg = loaded.scenario.actuator_test_rig;
  (void)assemble::scenario_muscle_type(loaded, "actuator_test_rig.muscle_type", cfg.muscle_type);
  if (cfg.supply_pressures_gauge.empty())
    throw InputError(dsl::source_of(loaded, "actuator_test_rig.supply_pressures_gauge"), "actuator_test_rig.supply_pressures_gauge", "no supply pressures to run");
}

bool run_actuator_rig(TaskContext& ctx) {
  const auto& loaded = ctx.loaded;
  const auto& cfg = loaded.scenario.actuator_test_rig;
  const auto type = assemble::scenario_muscle_type(loaded, "actuator_test_rig.muscle_type", cfg.muscle_type);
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
  record::write_columns_csv(ctx.run.file("signals.csv"), header, cols);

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
