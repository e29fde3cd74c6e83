// The gait task: a pre-planned tripod or the Cruse network drives all six legs through IK on
// the kinematic plant. Writes signals, gait events, metrics, the footfall diagram (figures 33
// and 37), the foot paths relative to the BC joints (figures 34 and 38) and the PEP targets.
#include <fmt/format.h>

#include <cmath>

#include "analysis/gait_metrics.h"
#include "assemble/controller_run.h"
#include "assemble/ik_setup.h"
#include "assemble/scenario_puppet.h"
#include "common/atomic_file.h"
#include "plot/figure.h"
#include "record/signal_scheme.h"
#include "tasks/figure_formats.h"
#include "tasks/footfall_figure.h"
#include "tasks/snapshots.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

constexpr double kIn = 0.0254;

// What the gait analysis reads of a run: the controller's gait events and Cruse counters, and
// the recorded foot targets, measured feet and PEP targets.
struct GaitRun {
  seam::RunResult run;
  std::vector<gait::GaitEvent> events;
  std::vector<std::int64_t> clamps, held;  // per leg: PEP clamp events, ticks held at the workspace edge
  std::vector<double> t;                   // log times [s]
  std::vector<std::vector<double>> pep;    // [leg][sample] PEP target x [m]
  std::vector<std::vector<Eigen::Vector3d>> target, foot;  // [leg][sample] commanded and measured foot [m]
  std::int64_t ik_off_target = 0;
  double end_time = 0;
};

GaitRun gait_run(const assemble::ControllerRun& run, const seam::RunResult& result, const model::Model& model) {
  GaitRun r;
  r.run = result;
  const auto& ctl = run.controller();
  r.events = ctl.gait().events();
  r.ik_off_target = ctl.ik_off_target();
  r.end_time = run.plant_seconds();
  const gait::CruseGait* cruse = ctl.cruse();
  for (int l = 0; l < static_cast<int>(model.legs.size()); ++l) {
    r.clamps.push_back(cruse ? cruse->clamp_count(l) : 0);
    r.held.push_back(cruse ? cruse->held_ticks(l) : 0);
  }
  const auto& mem = run.memory();
  const auto col = [&](const std::string& leg, const std::string& q) -> const std::vector<double>& {
    const auto* c = mem.find(record::leg_signal(leg, q));
    if (!c) throw RunError("the gait run did not record " + record::leg_signal(leg, q));
    return c->v;
  };
  for (const auto& leg : model.legs) {
    const auto& tx = col(leg.name, "target.x");
    if (r.t.empty()) r.t = *mem.find(record::leg_signal(leg.name, "target.x"))->t;
    const auto &ty = col(leg.name, "target.y"), &tz = col(leg.name, "target.z");
    const auto &fx = col(leg.name, "foot.x"), &fy = col(leg.name, "foot.y"), &fz = col(leg.name, "foot.z");
    r.pep.push_back(col(leg.name, "pep_target"));
    auto& target = r.target.emplace_back();
    auto& foot = r.foot.emplace_back();
    for (std::size_t k = 0; k < tx.size(); ++k) {
      target.emplace_back(tx[k], ty[k], tz[k]);
      foot.emplace_back(fx[k], fy[k], fz[k]);
    }
  }
  return r;
}

void write_events_csv(const std::filesystem::path& path, const model::Model& model, const std::vector<gait::GaitEvent>& events) {
  AtomicOutput out(path);
  out.stream() << "t [s],leg,event,x [in]\n";
  for (const auto& e : events)
    out.stream() << fmt::format("{:.6f},{},{},{:.6f}\n", e.t, model.legs[static_cast<std::size_t>(e.leg)].name,
                                e.liftoff ? "liftoff" : "touchdown", e.x / kIn);
  out.commit();
}

// Swing phases of each leg from its lift-off and touch-down events; a touch-down first means
// the leg started in swing at t = 0.
std::vector<TimeSpans> swing_spans(const model::Model& model, const GaitRun& r) {
  std::vector<TimeSpans> swing(model.legs.size());
  for (std::size_t l = 0; l < model.legs.size(); ++l) {
    std::optional<double> up;
    bool initial_swing = true;
    for (const auto& e : r.events) {
      if (e.leg != static_cast<int>(l)) continue;
      if (e.liftoff) up = e.t;
      else {
        swing[l].emplace_back(up ? *up : (initial_swing ? 0.0 : e.t), e.t);
        up.reset();
      }
      initial_swing = false;
    }
    if (up) swing[l].emplace_back(*up, r.end_time);
  }
  return swing;
}

plot::MultiFigure foot_paths(const model::Model& model, const GaitRun& r) {
  plot::MultiFigure m;
  m.title = "Foot paths relative to the BC joints (side view): commanded and measured";
  m.height_px = 1900;
  for (std::size_t l = 0; l < model.legs.size(); ++l) {
    plot::Figure f;
    f.xlabel = "x [in]";
    f.ylabel = model.legs[l].name + " z [in]";
    f.equal_aspect = true;
    plot::Series c, a;
    c.label = "commanded";
    a.label = "measured (FK)";
    a.style = plot::Series::Style::Points;
    a.width = 1.0;
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      c.x.push_back(r.target[l][k].x() / kIn);
      c.y.push_back(r.target[l][k].z() / kIn);
      a.x.push_back(r.foot[l][k].x() / kIn);
      a.y.push_back(r.foot[l][k].z() / kIn);
    }
    f.series.push_back(std::move(c));
    f.series.push_back(std::move(a));
    m.panels.push_back(std::move(f));
  }
  return m;
}

plot::Figure pep_traces(const model::Model& model, const GaitRun& r) {
  plot::Figure f;
  f.title = "PEP targets (nominal PEP shifted by the summed influences, clamped)";
  f.xlabel = "time [s]";
  f.ylabel = "PEP target x [in]";
  for (std::size_t l = 0; l < model.legs.size(); ++l) {
    plot::Series s;
    s.label = model.legs[l].name;
    s.x = r.t;
    for (double v : r.pep[l]) s.y.push_back(v / kIn);
    f.series.push_back(std::move(s));
  }
  return f;
}

}  // namespace

void validate_gait(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& g = loaded.scenario.gait;
  std::vector<Diagnostic> diags;
  auto bad = [&](const std::string& key, const std::string& msg, const std::string& hint) {
    diags.push_back({dsl::source_of(loaded, key), key, msg, hint});
  };
  if (!g.cruse.initial_phases.empty() && g.cruse.initial_phases.size() != model.legs.size())
    bad("gait.cruse.initial_phases", fmt::format("{} phases given for {} legs", g.cruse.initial_phases.size(), model.legs.size()),
        "one phase per leg in the order RF, RM, RR, LF, LM, LR");
  if (g.generator == dsl::GaitGenerator::Tripod)
    for (std::size_t i = 0; i < g.timeline.size(); ++i)
      if (g.timeline[i].speed)
        bad(fmt::format("gait.timeline[{}].speed", i), "the pre-planned tripod has a fixed period; speed events need the Cruse network",
            "set gait.generator: cruse, or change gait.tripod.period");
  for (std::size_t i = 0; i < g.timeline.size(); ++i)
    if (g.timeline[i].at.si > g.duration.si)
      bad(fmt::format("gait.timeline[{}].at", i), "the event comes after the end of the run", "");
  const double ratio = g.control_rate.si / g.log_rate.si;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1)
    bad("gait.log_rate", "the log rate does not divide the control rate", "e.g. control 1 kHz, log 100 Hz");
  if (loaded.scenario.backend != dsl::BackendKind::Kinematic)
    bad("backend", "the gait task runs on the kinematic plant", "backend: kinematic; for dynamics use task: walking");
  std::vector<std::string> legs;
  for (const auto& l : model.legs) legs.push_back(l.name);
  assemble::check_ik_config(loaded, model, legs, diags);
  if (!diags.empty()) throw InputError(std::move(diags));
  (void)assemble::scenario_puppet(loaded, model);  // refuses walking.puppet.file: it plays in the walking task
  assemble::backend_for(loaded).validate(loaded, model);
  (void)assemble::plan_gait(loaded, model);  // the workspace check: InputError before a run folder exists
  validate_snapshots(loaded, model, 0.0, g.duration.si);
}

bool run_gait(TaskContext& ctx) {
  const auto& s = ctx.loaded.scenario;
  const auto& model = ctx.model;
  ctx.progress.update("checking foot paths", 0, 1);
  const assemble::GaitPlan plan = assemble::plan_gait(ctx.loaded, model);
  ctx.progress.finish();
  // Warnings go to the report (and stderr), they do not stop the run.
  for (const auto& w : plan.report.warnings) fmt::print(stderr, "warning: {} (inside the workspace margin)\n", w.str());

  record::SignalRegistry registry;
  const int decimation = static_cast<int>(std::llround(s.gait.control_rate.si / s.gait.log_rate.si));
  assemble::ControllerRun run(ctx.loaded, model, plan, registry, {decimation, {"leg.**", "joint.**"}, ctx.run.dir(), s.output.signals});
  const auto result = run.run({.duration = s.gait.duration.si, .duration_key = "gait.duration", .stop = &ctx.stop, .folder = &ctx.run});
  const GaitRun r = gait_run(run, result, model);
  // The motion for the render block, held at the origin like the kinematic plant's body.
  const auto trace = analysis::walking_trace_from_signals(run.memory(), run.rig().plant().layout(), false);
  const auto snaps = write_snapshots(ctx, trace_timeline(model, trace, false));
  write_events_csv(ctx.run.file("gait_events.csv"), model, r.events);

  const auto gm = analysis::gait_metrics(r.events, static_cast<int>(model.legs.size()), s.gait.settle_threshold, r.end_time);
  const bool tripod = s.gait.generator == dsl::GaitGenerator::Tripod;
  std::vector<record::Metric> metrics;
  // The per-leg metrics use the second half of the run; a short run has too few steps there.
  const std::string half = fmt::format("the second half of the run ({:g} s to {:g} s), which the gait metrics use", 0.5 * r.end_time, r.end_time);
  auto with_why = [](record::Metric m, const std::string& why) {
    if (std::isnan(m.value)) m.why = why;
    return m;
  };
  for (std::size_t l = 0; l < model.legs.size(); ++l) {
    const auto& n = model.legs[l].name;
    const auto& lm = gm.legs[l];
    const std::string few_steps = "fewer than two lift-offs of " + n + " in " + half + "; run longer";
    metrics.push_back(with_why({n + " period", lm.period, "s", tripod ? "1.2 (fig. 33)" : ""}, few_steps));
    metrics.push_back(with_why({n + " duty factor", lm.duty_factor, "", tripod ? "0.5 (fig. 33)" : ""},
                               std::isnan(lm.period) ? few_steps : "no whole stance of " + n + " in " + half));
    metrics.push_back(with_why({n + " stance length", lm.stance_length / kIn, "in", ""}, "no whole stance of " + n + " in " + half));
    metrics.push_back(with_why({n + " steps per RF cycle", lm.steps_per_cycle, "", ""}, "no whole RF cycle in " + half));
    metrics.push_back(with_why({n + " phase lag behind RF", lm.phase_lag, "cycles", fmt::format("{} (tripod)", analysis::tripod_phase(static_cast<int>(l)))},
                               "no lift-off of " + n + " inside a whole RF cycle in " + half));
    metrics.push_back({n + " PEP clamps", static_cast<double>(r.clamps[l]), "", ""});
    metrics.push_back({n + " ticks held at the workspace edge", static_cast<double>(r.held[l]), "", ""});
  }
  metrics.push_back({"tripod settled", gm.settled ? 1.0 : 0.0, "", ""});
  const std::string unsettled = fmt::format("the legs did not keep the tripod relation for the last 3 RF cycles ({} RF cycles in all)", gm.rf_cycles);
  metrics.push_back(with_why({"tripod settle time", gm.settled ? gm.settle_time : std::nan(""), "s", ""}, unsettled));
  metrics.push_back(with_why({"tripod settle cycle", gm.settled ? static_cast<double>(gm.settle_cycle) : std::nan(""), "RF cycles", ""}, unsettled));
  metrics.push_back({"RF cycles", static_cast<double>(gm.rf_cycles), "", ""});
  metrics.push_back({"path warnings (points inside the workspace margin)", static_cast<double>(plan.report.warnings.size()), "", ""});
  metrics.push_back({"IK answers off target by > 0.05 in", static_cast<double>(r.ik_off_target), "", ""});
  ctx.run.write_metrics(metrics);

  const auto formats = figure_formats(s.output);
  std::vector<std::string> legs;
  for (const auto& l : model.legs) legs.push_back(l.name);
  plot::save_figure(footfall_figure(legs, swing_spans(model, r)), ctx.run.figures_dir() / "footfall", formats);
  plot::save_figure(foot_paths(model, r), ctx.run.figures_dir() / "foot_paths", formats);
  plot::save_figure(pep_traces(model, r), ctx.run.figures_dir() / "pep_targets", formats);

  record::Report rep;
  rep.title = fmt::format("Gait: {} ({})", s.name, tripod ? "pre-planned tripod" : "Cruse network");
  std::string summary = r.run.summary() + ".";
  if (const auto note = run.recording_note(); !note.empty()) summary += " " + note;
  if (!plan.report.warnings.empty()) {
    summary += " Path points inside the workspace margin:";
    for (const auto& w : plan.report.warnings) summary += "\n- " + w.str();
    summary += "\n";
  }
  rep.summary = summary;
  rep.facts = {{"task", fmt::format("gait on the kinematic plant, {:g} s (metrics over the second half)", s.gait.duration.si)}};
  for (auto& f : assemble::gait_facts(s)) rep.facts.push_back(std::move(f));
  rep.metrics = metrics;
  rep.figures = {"figures/footfall.png", "figures/foot_paths.png", "figures/pep_targets.png"};
  rep.figures.insert(rep.figures.end(), snaps.shown.begin(), snaps.shown.end());
  if (!snaps.note.empty()) rep.summary += "\n\n" + snaps.note;
  ctx.run.write_report(rep);
  fail_if_not_finished(r.run, ctx);
  return r.run.status != seam::RunStatus::Interrupted;
}

}  // namespace blaberus::tasks
