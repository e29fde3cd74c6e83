// The walking task: one control pipeline (gait -> IK -> joint control -> valves) on the
// kinematic plant or on the Bullet plant with its muscles, in the air, supported, on the ground
// or standing; chapter 6's metrics and chapter 7's figures from what it recorded.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "control/walking_controller.h"
#include "kinematics/forward.h"
#include "record/signal_files.h"
#include "render/robot_pose.h"
#include "sim/kinematic_plant.h"
#include "tasks/bullet_rig.h"
#include "tasks/figure_formats.h"
#include "tasks/gait_sim.h"
#include "tasks/ik_support.h"
#include "tasks/pneumatic_setup.h"
#include "tasks/snapshots.h"
#include "tasks/task.h"
#include "tasks/walking_metrics.h"

namespace blaberus::tasks {
namespace {


double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& R) {
  // Z-Y-X (yaw, pitch, roll) angles of the body.
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

bool holds_pose(const dsl::Scenario& s) { return s.walking.mode == dsl::WalkingMode::Standing; }

std::vector<double> pose_angles(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto pose = render::load_pose(model, path_from_key(loaded, "walking.initial.pose", loaded.scenario.walking.initial.pose));
  std::vector<double> q;
  for (const auto& leg : pose.q) q.insert(q.end(), leg.begin(), leg.end());
  return q;
}

struct Signals {
  std::vector<record::SignalId> q, q_des, line_p;
  std::vector<std::array<record::SignalId, 8>> leg;  // target xyz, foot xyz, stance, contact
  std::array<record::SignalId, 6> body;              // x y z roll pitch yaw
  record::SignalId air;
};

}  // namespace

void validate_walking(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& s = loaded.scenario;
  std::vector<Diagnostic> diags;
  auto bad = [&](const std::string& key, const std::string& msg, const std::string& hint) { diags.push_back({source_of(loaded, key), key, msg, hint}); };
  if (s.backend == dsl::BackendKind::Hardware)
    bad("backend", "the walking task runs on the kinematic or the bullet backend; the hardware plant is not built yet", "backend: bullet");
  if (s.backend == dsl::BackendKind::Kinematic && s.walking.mode != dsl::WalkingMode::Air)
    bad("walking.mode", "the kinematic plant has no ground: only air walking runs on it", "backend: bullet, or walking.mode: air");
  if (!model.find_leg(s.walking.figure_leg)) bad("walking.figure_leg", "no leg named '" + s.walking.figure_leg + "'", "RF, RM, RR, LF, LM or LR");
  if (holds_pose(s) && s.walking.initial.pose.empty())
    bad("walking.initial.pose", "standing holds a pose: name the pose file", "initial: {pose: poses/standing.yaml}");
  const double ratio = s.gait.control_rate.si / s.gait.log_rate.si;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1) bad("gait.log_rate", "the log rate does not divide the control rate", "e.g. control 1 kHz, log 100 Hz");
  if (s.walking.settle.si >= s.walking.duration.si) bad("walking.settle", "the metrics window is empty: settle is not before the end", "");
  std::vector<std::string> legs;
  for (const auto& l : model.legs) legs.push_back(l.name);
  check_ik_config(loaded, model, legs, diags);
  if (!diags.empty()) throw InputError(std::move(diags));
  (void)plan_gait(loaded, model);
  if (!s.walking.initial.pose.empty()) (void)pose_angles(loaded, model);
  if (s.backend == dsl::BackendKind::Bullet) validate_bullet_rig(loaded, model);
  validate_snapshots(loaded, model, 0.0, s.walking.duration.si);
}

bool run_walking(TaskContext& ctx) {
  const auto& loaded = ctx.loaded;
  const auto& s = loaded.scenario;
  const auto& model = ctx.model;
  const int nlegs = static_cast<int>(model.legs.size()), nj = model.joint_count();
  const GaitPlan plan = plan_gait(loaded, model);
  for (const auto& w : plan.report.warnings) fmt::print(stderr, "warning: {} (inside the workspace margin)\n", w.str());
  const bool bullet = s.backend == dsl::BackendKind::Bullet;

  // The plant first (the controller asks it what it accepts), then the start pose.
  std::unique_ptr<BulletRig> rig;
  std::unique_ptr<sim::KinematicPlant> kplant;
  sim::Plant* plant = nullptr;
  sim::Ticks per_control = 1;
  if (bullet) {
    rig = make_bullet_rig(loaded, model);
    plant = rig->plant.get();
    per_control = control_ticks(loaded);
  } else {
    kplant = std::make_unique<sim::KinematicPlant>(sim::layout_of(model), sim::Clock::from_hz(s.gait.control_rate.si));
    plant = kplant.get();
  }
  control::WalkingControllerSetup setup;
  setup.model = &model;
  setup.paths = plan.paths;
  setup.pep_ranges = plan.pep_ranges;
  setup.gait = &s.gait;
  setup.initial_phases = initial_phases(s);
  for (const auto& leg : model.legs) setup.solvers.push_back(make_leg_solver(loaded, model, leg, s.ik.method));
  setup.control_dt = 1.0 / s.gait.control_rate.si;
  const bool air = s.walking.mode == dsl::WalkingMode::Air;
  if (bullet) {
    setup.pneumatics = &rig->pneumatics;
    dsl::JointControlConfig jc = s.joint_control;
    if (!air && jc.ground) {
      jc.gains = jc.ground->gains;
      jc.joint_gains = jc.ground->joint_gains;
    }
    setup.joint_control = control::make_controller(jc, s.pneumatics.tensioning_reflex, rig->pneumatics, &loaded.sources);
  }
  const std::vector<double> pose = s.walking.initial.pose.empty() ? std::vector<double>{} : pose_angles(loaded, model);
  setup.hold_pose = holds_pose(s);
  setup.hold_q = pose;
  control::WalkingController controller(std::move(setup), *plant);
  const std::vector<double> q0 =
      pose.empty() ? std::vector<double>(controller.joint_targets().begin(), controller.joint_targets().end()) : pose;
  double standing = 0;
  if (bullet) {
    place_rig(*rig, loaded, model, q0);
    standing = rig->ground_height;
  } else {
    kplant = std::make_unique<sim::KinematicPlant>(sim::layout_of(model), sim::Clock::from_hz(s.gait.control_rate.si),
                                                   sim::KinematicPlantOptions{0.0, 0, q0});
    plant = kplant.get();
  }

  record::SignalRegistry registry;
  record::attach_signal_files(registry, ctx.run.dir(), {.csv = s.output.signals == dsl::SignalFormat::Csv, .hdf5 = s.output.signals == dsl::SignalFormat::Hdf5});
  const auto decimation = static_cast<std::int64_t>(std::llround(s.gait.control_rate.si / s.gait.log_rate.si));
  const int d = static_cast<int>(decimation);
  Signals sig;
  for (int j = 0; j < nj; ++j) {
    const auto& n = plant->layout().joint_name(j);
    sig.q.push_back(registry.add("joint." + n + ".q", "rad", d));
    sig.q_des.push_back(registry.add("joint." + n + ".q_des", "rad", d));
  }
  if (bullet)
    for (const auto& line : rig->pneumatics.lines) sig.line_p.push_back(registry.add("line." + line.name + ".p_gauge", "Pa", d));
  for (const auto& leg : model.legs) {
    const std::string p = "leg." + leg.name + ".";
    sig.leg.push_back({registry.add(p + "target.x", "m", d), registry.add(p + "target.y", "m", d), registry.add(p + "target.z", "m", d),
                       registry.add(p + "foot.x", "m", d), registry.add(p + "foot.y", "m", d), registry.add(p + "foot.z", "m", d),
                       registry.add(p + "stance", "1", d), registry.add(p + "contact", "1", d)});
  }
  const char* body_names[6] = {"body.x", "body.y", "body.z", "body.roll", "body.pitch", "body.yaw"};
  for (int i = 0; i < 6; ++i) sig.body[static_cast<std::size_t>(i)] = registry.add(body_names[i], i < 3 ? "m" : "rad", d);
  sig.air = registry.add("air_used", "std_l", d);
  registry.freeze();

  WalkingTrace tr;
  for (const auto& leg : model.legs) tr.leg_names.push_back(leg.name);
  for (int j = 0; j < nj; ++j) {
    tr.joint_names.push_back(plant->layout().joint_name(j));
    tr.joint_leg.push_back(plant->layout().joints[static_cast<std::size_t>(j)].leg_index);
  }
  tr.q_des.resize(static_cast<std::size_t>(nj));
  tr.q.resize(static_cast<std::size_t>(nj));
  tr.foot_des.resize(static_cast<std::size_t>(nlegs));
  tr.foot.resize(static_cast<std::size_t>(nlegs));
  tr.stance.resize(static_cast<std::size_t>(nlegs));
  if (bullet && !air) tr.foot_contact.resize(static_cast<std::size_t>(nlegs));
  tr.standing_height = standing;
  tr.body_height = model.body_height;
  tr.cycle_period = s.gait.generator == dsl::GaitGenerator::Tripod ? s.gait.tripod.period.si : 0.0;
  tr.settle = s.walking.settle.si;

  sim::RunLoop loop(*plant, plant->clock().rate_from_ticks("control period", per_control));
  sim::RunOptions ro;
  ro.duration = plant->clock().ticks("walking.duration", s.walking.duration.si);
  ro.stop = &ctx.stop;
  const double cpu0 = cpu_seconds();
  ctx.progress.update("walking", 0, 1);
  const auto observe = [&](const sim::StepView& v) {
    if (v.step % decimation != 0) return;
    const double t = v.time.seconds;
    tr.t.push_back(t);
    const auto qt = controller.joint_targets();
    for (int j = 0; j < nj; ++j) {
      const double q = v.sensors.joint(j).angle.value_or(std::nan(""));
      tr.q[static_cast<std::size_t>(j)].push_back(q);
      tr.q_des[static_cast<std::size_t>(j)].push_back(qt[static_cast<std::size_t>(j)]);
      registry.set(sig.q[static_cast<std::size_t>(j)], q);
      registry.set(sig.q_des[static_cast<std::size_t>(j)], qt[static_cast<std::size_t>(j)]);
    }
    Eigen::Vector3d body = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
    std::vector<char> touching(static_cast<std::size_t>(nlegs), 0);
    if (bullet) {
      const auto pose = rig->plant->world().body_pose();
      body = pose.translation();
      rpy = roll_pitch_yaw(pose.linear());
      touching = rig->plant->feet_touching();
      const auto* ps = rig->plant->pneumatic_state();
      for (std::size_t l = 0; l < sig.line_p.size(); ++l) registry.set(sig.line_p[l], ps->lines[l].pressure - rig->pneumatics.atmosphere);
      registry.set(sig.air, sim::standard_litres(rig->plant->air_used_kg()));
    }
    tr.body_pos.push_back(body);
    tr.body_rpy.push_back(rpy);
    for (int i = 0; i < 3; ++i) {
      registry.set(sig.body[static_cast<std::size_t>(i)], body(i));
      registry.set(sig.body[static_cast<std::size_t>(i + 3)], rpy(i));
    }
    for (int l = 0; l < nlegs; ++l) {
      const auto li = static_cast<std::size_t>(l);
      const auto& target = controller.foot_targets()[li];
      const auto& foot = controller.feet_measured()[li];
      tr.foot_des[li].push_back(target);
      tr.foot[li].push_back(foot);
      tr.stance[li].push_back(controller.stance(l) ? 1 : 0);
      if (!tr.foot_contact.empty()) tr.foot_contact[li].push_back(touching[li]);
      const auto& ls = sig.leg[li];
      for (int i = 0; i < 3; ++i) {
        registry.set(ls[static_cast<std::size_t>(i)], target(i));
        registry.set(ls[static_cast<std::size_t>(i + 3)], foot(i));
      }
      registry.set(ls[6], controller.stance(l) ? 1.0 : 0.0);
      registry.set(ls[7], touching[li] ? 1.0 : 0.0);
    }
    registry.sample(v.step, t);
    ctx.progress.update("walking", t, s.walking.duration.si);
  };
  const sim::RunResult result = loop.run(ro, [&](const sim::Sensors& sn, sim::Commands& c) { controller(sn, c); }, observe);
  ctx.progress.finish();
  registry.close();
  tr.cpu_seconds = cpu_seconds() - cpu0;
  tr.sim_seconds = plant->clock().seconds(result.end);
  if (bullet) {
    tr.air_used_std_litres = sim::standard_litres(rig->plant->air_used_kg());
    for (const auto& e : rig->plant->contact_events()) tr.contacts.push_back({e.t, e.leg, e.part, e.start});
  }

  nlohmann::json metrics = walking_metrics(tr);
  metrics["run"] = {{"status", std::string(sim::to_string(result.status))}, {"summary", result.summary()},
                    {"ik_off_target", controller.ik_off_target()}, {"backend", bullet ? "bullet" : "kinematic"},
                    {"mode", std::string(dsl::enum_name(s.walking.mode))}};
  if (bullet) {
    nlohmann::json pre = nlohmann::json::array();
    for (std::size_t j = 0; j < rig->precharge.torque_error.size(); ++j)
      pre.push_back({{"joint", tr.joint_names[j]}, {"torque", rig->load.torque.empty() ? 0.0 : rig->load.torque[j]}, {"missed_by", rig->precharge.torque_error[j]}});
    metrics["precharge"] = pre;
    metrics["terrain"] = rig->terrain.describe();
  }
  auto report_metrics = walking_report_metrics(metrics);
  ctx.run.write_metrics(report_metrics);
  write_file_atomic(ctx.run.file("walking_metrics.json"), metrics.dump(2) + "\n");
  if (bullet) {
    nlohmann::json links = nlohmann::json::array();
    for (const auto& l : rig->dynamics.links)
      links.push_back({{"joint", l.name}, {"segment", l.segment}, {"mass_kg", l.mass}, {"com_m", {l.com.x(), l.com.y(), l.com.z()}},
                       {"principal_inertia_kg_m2", {l.inertia.x(), l.inertia.y(), l.inertia.z()}}, {"inertia_assumed", l.inertia_assumed}});
    write_file_atomic(ctx.run.file("dynamics.json"),
                 nlohmann::json{{"body_mass_kg", rig->dynamics.body_mass}, {"links", links}}.dump(2) + "\n");
  }

  const auto formats = figure_formats(s.output);
  write_walking_figures(tr, ctx.run.figures_dir(), formats, s.walking.figure_leg);

  // Snapshots from the recorded motion.
  render::Timeline tl;
  tl.start = 0;
  tl.end = tr.t.empty() ? 0.0 : tr.t.back();
  tl.pose = [&](double t) {
    render::RobotPose p;
    std::size_t k = 0;
    while (k + 1 < tr.t.size() && tr.t[k + 1] <= t) ++k;
    for (const auto& leg : model.legs) {
      std::vector<double> q;
      for (int j = 0; j < leg.dof(); ++j) q.push_back(tr.q[static_cast<std::size_t>(leg.first_joint + j)].empty() ? 0.0 : tr.q[static_cast<std::size_t>(leg.first_joint + j)][k]);
      p.q.push_back(q);
      p.contact.push_back(tr.foot_contact.empty() ? 0 : tr.foot_contact[static_cast<std::size_t>(leg.index)][k]);
    }
    p.rest_on_ground = !bullet;
    if (bullet && k < tr.body_pos.size()) {
      const auto& r = tr.body_rpy[k];
      p.body.linear() = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
      p.body.translation() = tr.body_pos[k];
    }
    return p;
  };
  std::vector<std::filesystem::path> figures{"figures/joint_angles_" + s.walking.figure_leg + ".png", "figures/foot_paths.png",
                                              "figures/body_bounce.png", "figures/footfall.png"};
  const auto snaps = write_snapshots(ctx, tl);
  figures.insert(figures.end(), snaps.begin(), snaps.end());

  record::Report rep;
  rep.title = fmt::format("Walking: {} ({}, {})", s.name, bullet ? "Bullet" : "kinematic", dsl::enum_name(s.walking.mode));
  rep.summary = result.summary() + ".";
  for (const auto& f : result.faults) rep.summary += "\n- " + f.str();
  rep.metrics = report_metrics;
  rep.figures = figures;
  ctx.run.write_report(rep);
  return result.status != sim::RunStatus::Interrupted;
}

}  // namespace blaberus::tasks
