// The walking task: one control pipeline (gait -> IK -> joint control -> valves) on the
// scenario's backend, in the air, supported, on the ground or standing; chapter 6's metrics and
// chapter 7's figures from what it recorded.
#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <numbers>
#include <optional>
#include <nlohmann/json.hpp>

#include <chrono>

#include "analysis/standing_balance.h"
#include "analysis/clearance.h"
#include "analysis/walking_metrics.h"
#include "tasks/animal_comparison.h"
#include "tasks/joint_angle_export.h"
#include "analysis/walking_report.h"
#include "assemble/controller_run.h"
#include "assemble/controller_setup.h"
#include "assemble/ik_setup.h"
#include "assemble/scenario_puppet.h"
#include "common/atomic_file.h"
#include "tasks/figure_formats.h"
#include "tasks/snapshots.h"
#include "tasks/task.h"
#include "tasks/walking_capacity.h"
#include "tasks/walking_figures.h"
#include "record/signal_scheme.h"

namespace blaberus::tasks {
namespace {

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

// joint_control.kind stance_force: what the stance controller counted over the run.
nlohmann::json stance_control_metrics(const control::StanceController& c) {
  const auto& n = c.counters();
  const double joint_ticks = static_cast<double>(n.ticks) * static_cast<double>(c.demands().size() / 2);
  return {{"ticks", n.ticks},
          {"torque_shortfall_joint_ticks", n.torque_shortfalls},
          {"torque_shortfall_fraction", joint_ticks > 0 ? static_cast<double>(n.torque_shortfalls) / joint_ticks : 0.0},
          {"stiffness_shortfall_joint_ticks", n.stiffness_shortfalls},
          {"touchdowns", n.touchdowns},
          {"touchdowns_by_height", n.touchdowns_by_height},
          {"touchdowns_by_force", n.touchdowns_by_force},
          {"liftoffs", n.liftoffs},
          {"slew_limited_line_ticks", n.limited_steps},
          {"largest_demand_step_kpa", n.largest_demand_step / 1e3},
          {"distribution_unmet_ticks", n.distribution_unmet},
          {"no_body_estimate_ticks", n.no_body_estimate},
          {"touchdown_detection", "measured foot height (forward kinematics of the angle readings) against the plane of the other stance feet, "
                                  "or the foot force the line pressures' joint torques imply"}};
}

const std::vector<std::string>& walking_analysed_signals() {
  static const std::vector<std::string> keep{"joint.**", "leg.**", "body.*", record::kStanceSpeedSignal};  // leg.** keeps leg.*.load for standing
  return keep;
}

void validate_walking(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& s = loaded.scenario;
  const auto& backend = assemble::backend_for(loaded);
  std::vector<Diagnostic> diags;
  auto bad = [&](const std::string& key, const std::string& msg, const std::string& hint) { diags.push_back({dsl::source_of(loaded, key), key, msg, hint}); };
  if (!backend.declare(loaded, model).has_ground && s.walking.mode != dsl::WalkingMode::Air)
    bad("walking.mode", fmt::format("the {} plant has no ground: only air walking runs on it", dsl::enum_name(s.backend)),
        "backend: bullet, or walking.mode: air");
  if (!model.find_leg(s.walking.figure_leg)) bad("walking.figure_leg", "no leg named '" + s.walking.figure_leg + "'", "RF, RM, RR, LF, LM or LR");
  if (s.walking.mode == dsl::WalkingMode::Standing && s.walking.initial.pose.empty())
    bad("walking.initial.pose", "standing holds a pose: name the pose file", "initial: {pose: poses/standing.yaml}");
  const double ratio = s.gait.control_rate.si / s.gait.log_rate.si;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1) bad("gait.log_rate", "the log rate does not divide the control rate", "e.g. control 1 kHz, log 100 Hz");
  if (s.walking.settle.si >= s.walking.duration.si) bad("walking.settle", "the metrics window is empty: settle is not before the end", "");
  for (const auto& c : s.output.joint_angle_conventions)
    if (!convention_named(c)) bad("output.joint_angle_conventions", "no angle convention '" + c + "'", "engine, appendix, yobotics or cockroach");
  std::vector<std::string> legs;
  for (const auto& l : model.legs) legs.push_back(l.name);
  assemble::check_ik_config(loaded, model, legs, diags);
  if (!diags.empty()) throw InputError(std::move(diags));
  validate_animal_comparison(loaded, model);
  (void)assemble::plan_gait(loaded, model);
  (void)assemble::initial_pose(loaded, model);
  (void)assemble::scenario_puppet(loaded, model);  // read and checked: a file that fails never starts a run
  backend.validate(loaded, model);
  validate_snapshots(loaded, model, 0.0, s.walking.duration.si);
}

bool run_walking(TaskContext& ctx) {
  const auto& loaded = ctx.loaded;
  const auto& s = loaded.scenario;
  const auto& model = ctx.model;
  const auto wall0 = std::chrono::steady_clock::now();
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(); };
  const auto plan = assemble::plan_gait(loaded, model);
  // A puppet file's targets were checked on their own; the gait's paths move no joint then.
  if (s.walking.puppet.file.empty())
    for (const auto& w : plan.report.warnings) fmt::print(stderr, "warning: {} (inside the workspace margin)\n", w.str());

  record::SignalRegistry registry;
  const int decimation = static_cast<int>(std::llround(s.gait.control_rate.si / s.gait.log_rate.si));
  assemble::ControllerRun run(loaded, model, plan, registry, {decimation, walking_analysed_signals(), ctx.run.dir(), s.output.signals});
  const double cpu0 = cpu_seconds();
  ctx.timing.setup_s = seconds_since(wall0);
  const auto stepping0 = std::chrono::steady_clock::now();
  const seam::RunResult result = run.run({.duration = s.walking.duration.si,
                                          .duration_key = "walking.duration",
                                          .stop = &ctx.stop,
                                          .progress = &ctx.progress,
                                          .progress_label = "walking",
                                          .folder = &ctx.run});
  ctx.timing.stepping_s = seconds_since(stepping0);
  auto& rig = run.rig();

  analysis::WalkingTrace tr = analysis::walking_trace_from_signals(run.memory(), rig.plant().layout(), rig.feet_meet_ground());
  tr.cpu_seconds = cpu_seconds() - cpu0;
  tr.sim_seconds = run.plant_seconds();
  tr.standing_height = rig.standing_height();
  tr.body_height = model.body_height;
  tr.cycle_period = s.gait.generator == dsl::GaitGenerator::Tripod ? s.gait.tripod.period.si : 0.0;
  tr.settle = s.walking.settle.si;
  tr.air_used_std_litres = rig.air_used_std_litres();
  tr.contacts = rig.contact_events();
  if (rig.feet_meet_ground() && rig.body_in_world())
    tr.clearance = analysis::clearance_heights(model, tr, [&rig](double x, double y) { return rig.ground_z(x, y); });

  nlohmann::json metrics = analysis::walking_metrics(tr);
  metrics["run"] = {{"status", std::string(seam::to_string(result.status))}, {"summary", result.summary()},
                    {"ik_off_target", run.controller().ik_off_target()}, {"backend", std::string(dsl::enum_name(s.backend))},
                    {"mode", std::string(dsl::enum_name(s.walking.mode))}, {"gait", std::string(dsl::enum_name(s.gait.generator))}};
  const puppet::PuppetPlayback* puppet = run.controller().playback();
  // A run longer than its puppet file holds the file's last row for the rest of it (the report
  // says so when that is more than a row's time: a recorded run's file ends a row before its end).
  const double held = puppet ? std::max(0.0, tr.sim_seconds - puppet->file().duration()) : 0.0;
  if (puppet)
    metrics["run"]["puppet"] = {{"file", puppet->file().file.string()}, {"source", puppet->file().source}, {"rows", puppet->file().rows()},
                                {"rate_hz", puppet->file().rate}, {"duration_s", puppet->file().duration()}, {"last_row_held_s", held}};
  rig.add_metrics(metrics);
  if (const auto* sc = run.controller().stance_control()) metrics["stance_control"] = stance_control_metrics(*sc);
  // Cost of transport in the robot's own currency: standard litres per metre walked in the window.
  if (const auto& fv = metrics["forward_velocity"]; fv.value("m_per_s", nlohmann::json()).is_number() && metrics["air"].value("std_litres_per_s", nlohmann::json()).is_number()) {
    const double v = fv["m_per_s"].get<double>();
    if (v > 1e-4) metrics["air"]["std_litres_per_m"] = metrics["air"]["std_litres_per_s"].get<double>() / v;
  }
  // Seed 10.4 while walking on the ground (the standing check is balance.actuator_capacity).
  if (s.walking.mode == dsl::WalkingMode::Ground && rig.robot_dynamics() && rig.pneumatic_model())
    metrics["walking_capacity"] = walking_capacity(model, *rig.robot_dynamics(), *rig.pneumatic_model(), tr, s.dynamics.gravity.si);
  std::vector<record::Table> tables;
  if (s.walking.mode == dsl::WalkingMode::Standing && metrics.contains("balance") && metrics["balance"].contains("inverse_statics")) {
    analysis::StaticSupport is;
    const auto& isj = metrics["balance"]["inverse_statics"];
    is.foot_force = isj["foot_force_N"].get<std::vector<double>>();
    for (const auto& f : isj["feet_body_m"]) is.feet.emplace_back(f[0].get<double>(), f[1].get<double>(), f[2].get<double>());
    std::vector<Eigen::Vector3d> attachments;
    for (const auto& leg : model.legs) attachments.push_back(leg.attachment);
    metrics["standing_balance"] = analysis::standing_balance(tr, attachments, is, model.body_length);
    tables.push_back(analysis::standing_balance_table(metrics["standing_balance"]));
  }
  // Seed 9.5: the joints against the animal's walking range, over the metrics window.
  std::optional<AnimalComparison> animal;
  if (s.output.animal_comparison && !tr.t.empty()) {
    const bool windowed = metrics.contains("window") && metrics["window"].value("start_s", nlohmann::json()).is_number();
    const double t0 = windowed ? metrics["window"]["start_s"].get<double>() : s.walking.settle.si;
    const double t1 = windowed ? metrics["window"]["end_s"].get<double>() : tr.t.back();
    animal = write_animal_comparison(loaded, model, tr, t0, t1, ctx.run.dir(), ctx.run.figures_dir(), figure_formats(s.output));
    metrics["animal_range"] = animal->json;
  }
  auto report_metrics = analysis::walking_report_metrics(metrics);
  if (animal) report_metrics.insert(report_metrics.end(), animal->metrics.begin(), animal->metrics.end());
  ctx.run.write_metrics(report_metrics);
  write_file_atomic(ctx.run.file("walking_metrics.json"), metrics.dump(2) + "\n");
  rig.write_files(ctx.run);
  for (const auto& c : s.output.joint_angle_conventions)
    write_joint_angles_csv(ctx.run.file("joint_angles_" + c + ".csv"), model, tr, *convention_named(c));

  write_walking_figures(tr, ctx.run.figures_dir(), figure_formats(s.output), s.walking.figure_leg);
  std::vector<std::filesystem::path> figures{"figures/joint_angles_" + s.walking.figure_leg + ".png", "figures/foot_paths.png",
                                              "figures/body_bounce.png", "figures/footfall.png"};
  const auto snaps = write_snapshots(ctx, trace_timeline(model, tr, rig.body_in_world()));
  figures.insert(figures.end(), snaps.shown.begin(), snaps.shown.end());

  record::Report rep;
  rep.title = fmt::format("Walking: {} ({}, {})", s.name, rig.label(), dsl::enum_name(s.walking.mode));
  rep.summary = result.summary() + ".";
  for (const auto& f : result.faults) rep.summary += "\n- " + f.str();
  std::string puppet_note;
  if (puppet && held > 1 / puppet->file().rate + 1e-9)
    puppet_note = fmt::format("The puppet file ends at {:g} s: the run held its last row for the remaining {:g} s.", puppet->file().duration(), held);
  for (const auto& note : {snaps.note, run.recording_note(), puppet_note})
    if (!note.empty()) rep.summary += "\n\n" + note;
  rep.facts = {{"task", fmt::format("walking, {} mode, {:g} s (metrics after {:g} s)", dsl::enum_name(s.walking.mode), s.walking.duration.si,
                                    s.walking.settle.si)},
               {"backend", rig.label()}};
  if (puppet)
    rep.facts.push_back({"targets", fmt::format("puppet file `{}` ({} rows at {:g} Hz, {:g} s; {}), checked against the {} ROM + {:g} deg and {:g} deg/s; "
                                                "the gait below does not move the joints",
                                                s.walking.puppet.file, puppet->file().rows(), puppet->file().rate, puppet->file().duration(),
                                                puppet->file().source.empty() ? "no source given" : puppet->file().source, model.rom_set,
                                                s.walking.puppet.rom_margin.si * 180 / std::numbers::pi, s.walking.puppet.max_joint_speed.si * 180 / std::numbers::pi)});
  for (auto& f : assemble::gait_facts(s)) rep.facts.push_back(std::move(f));
  rep.metrics = analysis::walking_report_metrics(metrics, false);
  rep.tables = {analysis::walking_joint_error_table(metrics)};
  rep.tables.insert(rep.tables.end(), tables.begin(), tables.end());
  if (animal) {
    rep.metrics.insert(rep.metrics.end(), animal->metrics.begin(), animal->metrics.end());
    rep.tables.push_back(animal->table);
    figures.insert(figures.end(), animal->figures.begin(), animal->figures.end());
  }
  rep.figures = figures;
  ctx.run.write_report(rep);
  fail_if_not_finished(result, ctx);
  return result.status != seam::RunStatus::Interrupted;
}

}  // namespace blaberus::tasks
