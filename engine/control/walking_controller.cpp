#include "control/walking_controller.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.h"
#include "gait/tripod.h"
#include "kinematics/forward.h"

namespace blaberus::control {
namespace {

constexpr double kOffTarget = 0.05 * 0.0254;  // [m]
constexpr const char* kName = "walking controller";

std::size_t at(int i) { return static_cast<std::size_t>(i); }

}  // namespace

seam::ControllerNeeds WalkingController::needs(const WalkingControllerSetup& setup, const seam::PlantInterfaces& plant) {
  using seam::CommandInterface;
  const seam::InterfaceSet produces =
      setup.pneumatics ? CommandInterface::Position | CommandInterface::ValveDuty : seam::InterfaceSet(CommandInterface::Position);
  auto n = seam::ControllerNeeds::uniform(kName, plant.layout, produces, seam::JointSensor::Angle);
  // The stance controller's pressure loops read both lines everywhere; P/PD only for the reflex.
  const bool reflex = setup.pneumatics && (setup.joint_control.reflex || setup.joint_control.kind == dsl::JointControlKind::StanceForce);
  for (std::size_t j = 0; j < n.reads.size() && j < plant.accepts.size(); ++j)
    if (reflex && !plant.accepts[j].contains(CommandInterface::Position)) n.reads[j] = n.reads[j] | seam::kLinePressures;
  return n;
}

WalkingController::WalkingController(WalkingControllerSetup setup, const seam::PlantInterfaces& plant) : s_(std::move(setup)) {
  check_setup(plant);
  const model::Model& m = *s_.model;
  const std::size_t nj = at(m.joint_count()), nl = m.legs.size();
  q_target_.assign(nj, 0.0);
  duties_.assign(nj * seam::kValvesPerJoint, 0.0);
  rates_ = VelocityEstimator(static_cast<int>(nj), s_.joint_control.velocity_cutoff);
  measured_x_.assign(nl, 0.0);
  feet_.assign(nl, Eigen::Vector3d::Zero());
  foot_targets_.assign(nl, Eigen::Vector3d::Zero());
  int max_dof = 0;
  for (const auto& leg : m.legs) max_dof = std::max(max_dof, leg.dof());
  leg_q_.assign(at(max_dof), 0.0);
  choose_interfaces(plant);

  if (s_.puppet) {
    playback_.emplace(s_.puppet);
    play(0.0);  // the first row: where a plant is opened
    return;
  }
  if (s_.hold_pose) {
    q_target_ = s_.hold_q;
    for (std::size_t l = 0; l < nl; ++l)
      foot_targets_[l] = kinematics::foot_position(m.legs[l], std::span<const double>(q_target_).subspan(at(m.legs[l].first_joint), at(m.legs[l].dof())));
    return;
  }
  const dsl::GaitConfig& g = *s_.gait;
  if (g.generator == dsl::GaitGenerator::Tripod) {
    gait_ = std::make_unique<gait::TripodGait>(s_.paths, g.tripod.period.si, g.tripod.stance_fraction);
  } else {
    auto o = gait::cruse_options(g, s_.control_dt);
    o.pep_ranges = s_.pep_ranges;
    o.initial_phases = s_.initial_phases;
    auto c = std::make_unique<gait::CruseGait>(s_.paths, o);
    cruse_ = c.get();
    gait_ = std::move(c);
  }
  timeline_ = g.timeline;
  std::stable_sort(timeline_.begin(), timeline_.end(), [](const auto& a, const auto& b) { return a.at.si < b.at.si; });
  // The first pose, from the gait's first targets. The MMP solver is warm-started from its last
  // answer, so this solve is also what the first tick's solve starts from.
  for (std::size_t l = 0; l < nl; ++l) {
    const Eigen::Vector3d& target = gait_->legs()[l].target;
    foot_targets_[l] = target;
    const ik::JointVector q = s_.solvers[l].solve(target);
    for (int j = 0; j < m.legs[l].dof(); ++j) q_target_[at(m.legs[l].first_joint + j)] = q(j);
  }
}

void WalkingController::check_setup(const seam::PlantInterfaces& plant) {
  if (!s_.model) throw InputError(std::string(kName) + ": no model");
  const model::Model& m = *s_.model;
  const int nj = m.joint_count();
  const std::size_t nl = m.legs.size();
  if (!(s_.control_dt > 0.0) || !std::isfinite(s_.control_dt))
    throw InputError(fmt::format("{}: the control period must be positive, not {} s", kName, s_.control_dt));
  if (plant.layout.joint_count() != nj)
    throw InputError(fmt::format("{} drives {} joints but plant '{}' has {}", kName, nj, plant.name, plant.layout.joint_count()));
  for (const auto& leg : m.legs)
    for (int j = 0; j < leg.dof(); ++j) {
      const std::string want = leg.name + "." + leg.joints[at(j)];
      if (plant.layout.joint_name(leg.first_joint + j) != want)
        throw InputError(fmt::format("plant '{}' has joint {} where the model has {}", plant.name,
                                     plant.layout.joint_name(leg.first_joint + j), want));
    }
  if (s_.puppet) {
    if (s_.hold_pose) throw InputError(std::string(kName) + ": a puppet file to play and a pose to hold at once");
    const auto& joints = s_.puppet->joints;
    for (const auto& leg : m.legs)
      for (int j = 0; j < leg.dof(); ++j) {
        const auto i = at(leg.first_joint + j);
        if (i >= joints.size() || joints[i] != leg.name + "." + leg.joints[at(j)])
          throw InputError(fmt::format("{}: the puppet file has {} where the model has {}.{}", kName, i < joints.size() ? joints[i] : "no joint",
                                       leg.name, leg.joints[at(j)]));
      }
    if (joints.size() != at(nj)) throw InputError(fmt::format("{}: the puppet file has {} joints, the model {}", kName, joints.size(), nj));
    if (s_.puppet->legs.size() != nl) throw InputError(fmt::format("{}: the puppet file has {} legs, the model {}", kName, s_.puppet->legs.size(), nl));
    return;
  }
  if (s_.hold_pose) {
    if (static_cast<int>(s_.hold_q.size()) != nj)
      throw InputError(fmt::format("{}: {} angles to hold for {} joints", kName, s_.hold_q.size(), nj));
    for (double q : s_.hold_q)
      if (!std::isfinite(q)) throw InputError(fmt::format("{}: an angle to hold is {}", kName, q));
    return;
  }
  if (!s_.gait) throw InputError(std::string(kName) + ": no gait configuration (or set hold_pose)");
  if (s_.paths.size() != nl || s_.solvers.size() != nl)
    throw InputError(fmt::format("{}: {} foot paths and {} IK solvers for {} legs", kName, s_.paths.size(), s_.solvers.size(), nl));
  if (s_.gait->generator == dsl::GaitGenerator::Tripod)
    for (std::size_t i = 0; i < s_.gait->timeline.size(); ++i)
      if (s_.gait->timeline[i].speed)
        throw InputError(fmt::format("gait.timeline[{}].speed: the pre-planned tripod has a fixed period; speed events need the Cruse network", i));
}

void WalkingController::choose_interfaces(const seam::PlantInterfaces& plant) {
  using seam::CommandInterface;
  try {
    seam::check_compatible(needs(s_, plant), plant);
  } catch (const InputError& e) {
    // The one hint check_compatible cannot give: valve duties need the robot's pneumatics.
    bool valves = false;
    for (const auto& a : plant.accepts) valves = valves || (a.contains(CommandInterface::ValveDuty) && !a.contains(CommandInterface::Position));
    if (!s_.pneumatics && valves) throw InputError(std::string(e.what()) + "; valve duties need the robot's pneumatics");
    throw;
  }
  const int nj = plant.layout.joint_count();
  mode_.assign(at(nj), CommandInterface::Position);
  for (int j = 0; j < nj; ++j) {
    if (plant.accepts[at(j)].contains(CommandInterface::Position)) continue;
    mode_[at(j)] = CommandInterface::ValveDuty;  // check_compatible: the only other interface produced
    any_valves_ = true;
  }
  if (!any_valves_) return;
  const auto& pm = *s_.pneumatics;
  if (pm.joint_count() != nj)
    throw InputError(fmt::format("{}: the pneumatics actuate {} joints, the plant has {}", kName, pm.joint_count(), nj));
  if (static_cast<int>(s_.joint_control.gains.size()) != nj)
    throw InputError(fmt::format("{}: joint control has gains for {} joints, the plant has {}", kName, s_.joint_control.gains.size(), nj));
  if (s_.joint_control.kind == dsl::JointControlKind::StanceForce) {
    if (!s_.stance_control) throw InputError(fmt::format("{}: joint_control.kind stance_force without stance_control settings", kName));
    for (int j = 0; j < nj; ++j)
      if (mode_[at(j)] != CommandInterface::ValveDuty)
        throw InputError(fmt::format("joint_control.kind: stance_force drives every joint through its valves, and plant '{}' takes position targets on {}",
                                     plant.name, plant.layout.joint_name(j)));
    stance_.emplace(*s_.model, pm, *s_.stance_control, s_.control_dt);
    gait_stance_.assign(s_.model->legs.size(), 1);
    return;
  }
  if (s_.joint_control.kind == dsl::JointControlKind::Torque)
    throw InputError(fmt::format("joint_control.kind: torque control needs a torque demand, and the {} makes joint angle targets "
                                 "(plant '{}' takes valve duties on joint {}); use p or pd",
                                 kName, plant.name, plant.layout.joint_name(static_cast<int>(
                                                        std::find(mode_.begin(), mode_.end(), CommandInterface::ValveDuty) - mode_.begin()))));
}

void WalkingController::operator()(const seam::Sensors& sensors, seam::Commands& cmd) {
  measure(sensors);
  t_ = sensors.time.seconds;
  if (playback_)
    play(t_);
  else if (gait_)
    plan(t_);
  for (int j = 0; j < static_cast<int>(mode_.size()); ++j)
    if (mode_[at(j)] == seam::CommandInterface::Position) cmd.set_position(j, q_target_[at(j)]);
  if (any_valves_) drive_valves(sensors, cmd);
  ++step_;
}

void WalkingController::measure(const seam::Sensors& sensors) {
  const model::Model& m = *s_.model;
  for (std::size_t l = 0; l < m.legs.size(); ++l) {
    const auto& leg = m.legs[l];
    for (int j = 0; j < leg.dof(); ++j) leg_q_[at(j)] = sensors.joint(leg.first_joint + j).angle.value_or(0.0);
    feet_[l] = kinematics::foot_position(leg, std::span<const double>(leg_q_).first(at(leg.dof())));
    measured_x_[l] = feet_[l].x();
  }
}

void WalkingController::plan(double t) {
  const double dt = s_.control_dt;
  while (next_event_ < timeline_.size() && timeline_[next_event_].at.si <= t + 0.5 * dt) {
    if (timeline_[next_event_].speed) command_speed(timeline_[next_event_].speed->si);
    ++next_event_;
  }
  // The first tick plays the gait's initial state, the pose the constructor solved.
  if (step_ > 0) gait_->step(t, dt, measured_x_);
  const model::Model& m = *s_.model;
  for (std::size_t l = 0; l < m.legs.size(); ++l) {
    const auto& leg = m.legs[l];
    const Eigen::Vector3d& target = gait_->legs()[l].target;
    foot_targets_[l] = target;
    const ik::JointVector q = s_.solvers[l].solve(target);
    if ((kinematics::foot_position(leg, ik::as_span(q)) - target).norm() > kOffTarget) ++ik_off_;
    for (int j = 0; j < leg.dof(); ++j) q_target_[at(leg.first_joint + j)] = q(j);
  }
}

void WalkingController::play(double t) {
  playback_->targets(t, q_target_);
  const model::Model& m = *s_.model;
  for (std::size_t l = 0; l < m.legs.size(); ++l)
    foot_targets_[l] = kinematics::foot_position(m.legs[l], std::span<const double>(q_target_).subspan(at(m.legs[l].first_joint), at(m.legs[l].dof())));
}

void WalkingController::drive_valves(const seam::Sensors& sensors, seam::Commands& cmd) {
  if (stance_) {
    for (std::size_t l = 0; l < gait_stance_.size(); ++l) gait_stance_[l] = stance(static_cast<int>(l)) ? 1 : 0;
    stance_->step(sensors, q_target_, gait_stance_, cmd, duties_);
    return;
  }
  const auto& pm = *s_.pneumatics;
  const auto& c = s_.joint_control;
  const double t = sensors.time.seconds;
  for (int j = 0; j < static_cast<int>(mode_.size()); ++j) {
    if (mode_[at(j)] != seam::CommandInterface::ValveDuty) continue;
    const seam::JointSensors& js = sensors.joint(j);
    std::array<double, seam::kValvesPerJoint> d{};  // closed: without an angle the air stays trapped
    if (js.angle) {
      JointFeedback f;
      f.q = *js.angle;
      f.qdot = rates_.update(j, f.q, t);  // never js.velocity: Robot V measures none
      d = joint_duties(joint_demand(c.kind, c.gains[at(j)], JointDemand{q_target_[at(j)], 0.0}, f), pm.joints[at(j)].flexion, c.deadband);
    }
    if (c.reflex && js.flexor_pressure && js.extensor_pressure) {
      const double p_gauge[2] = {*js.flexor_pressure - pm.atmosphere, *js.extensor_pressure - pm.atmosphere};
      const auto p_min = reflex_minimums(pm, j, js.angle);  // where the joint is
      apply_reflex(d, p_gauge, p_min.data(), c.reflex_gain);
    }
    cmd.set_duties(j, d);
    std::copy(d.begin(), d.end(), duties_.begin() + static_cast<std::ptrdiff_t>(seam::kValvesPerJoint * j));
  }
}

bool WalkingController::stance(int leg) const {
  if (playback_) return playback_->stance(t_, at(leg));
  return gait_ ? gait_->legs().at(at(leg)).stance : true;
}

double WalkingController::stance_speed() const {
  if (cruse_) return cruse_->stance_speed();
  if (!gait_) return 0.0;
  // Every tripod leg covers its stroke in the same stance time; the front leg is the reference.
  return s_.paths[0].stroke() / (s_.gait->tripod.period.si * s_.gait->tripod.stance_fraction);
}

double WalkingController::pep_target(int leg) const {
  if (playback_) return std::numeric_limits<double>::quiet_NaN();  // a file has no PEP
  if (cruse_) return cruse_->pep_target(leg);
  if (at(leg) < s_.paths.size()) return s_.paths[at(leg)].pep;
  return std::numeric_limits<double>::quiet_NaN();
}

const gait::Gait& WalkingController::gait() const {
  if (!gait_) throw RunError(std::string(kName) + (playback_ ? " plays a puppet file" : " holds a pose") + "; it has no gait");
  return *gait_;
}

void WalkingController::command_speed(double v) {
  if (!cruse_)
    throw InputError(gait_       ? "the pre-planned tripod has a fixed period; speed changes need the Cruse network"
                     : playback_ ? std::string(kName) + " plays a puppet file; its targets are fixed"
                                 : std::string(kName) + " holds a pose; it has no speed to change");
  cruse_->command_speed(v);
}

}  // namespace blaberus::control
