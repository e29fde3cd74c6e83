#pragma once
// The control pipeline as one object that runs unchanged on every plant (kinematic, Bullet,
// hardware): gait -> foot targets -> IK -> joint targets (or a puppet file's joint targets,
// interpolated at the control rate, with FK of them as the foot targets), and on joints where the
// plant takes valve duties, joint control with the tensioning reflex -> duty cycles. It is made from a
// plant's declaration (seam::PlantInterfaces), before any plant is opened, and sees the plant only
// through Sensors and Commands; which interface each joint gets is decided once, when it is made.
//
// What it needs of a plant (checked by seam::check_compatible when it is made): position targets
// or valve duties on every joint and an angle sensor on every joint; on a valve-driven joint with
// the tensioning reflex on, both line pressures. It never reads a velocity, in simulation as on
// the robot (which has no velocity sensors): PD's rate is estimated from the angle readings, a
// backward difference through a first-order low pass (control/velocity_estimator.h, cutoff
// joint_control.velocity_filter).
//
// Sensor dropouts, per joint and per tick (a real robot has them):
//   - no angle reading: forward kinematics counts the joint as 0 rad (as the gait tasks always
//     did) and a valve-driven joint closes its valves (its air stays trapped) that tick, apart
//     from an inlet the tensioning reflex opens; the next reading's difference spans the gap;
//   - a line pressure missing: the tensioning reflex is off on that joint for the tick, the
//     P/PD demand still acts.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "control/joint_control.h"
#include "control/stance_control.h"
#include "control/velocity_estimator.h"
#include "dsl/gait_config.h"
#include "gait/cruse.h"
#include "gait/foot_path.h"
#include "gait/generator.h"
#include "gait/path_check.h"
#include "ik/leg_solver.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "puppet/puppet_file.h"
#include "puppet/puppet_playback.h"
#include "seam/commands.h"
#include "seam/interfaces.h"
#include "seam/sensors.h"

namespace blaberus::control {

// Filled from a scenario by assemble::walking_controller_setup (one builder for every task and the
// benchmark), or by hand in the controller's unit tests.
struct WalkingControllerSetup {
  const model::Model* model = nullptr;
  std::vector<gait::FootPath> paths;       // per leg, canonical order (assemble::plan_gait)
  std::vector<gait::PepRange> pep_ranges;  // per leg (cruse)
  const dsl::GaitConfig* gait = nullptr;   // generator, tripod, cruse, timeline
  std::vector<double> initial_phases;      // cruse
  std::vector<ik::LegSolver> solvers;      // one per leg, canonical order (assemble::make_leg_solver)
  double control_dt = 0;                   // [s]
  // Only for plants that take valve duties:
  const pneumatics::PneumaticModel* pneumatics = nullptr;
  ControllerSettings joint_control;  // make_controller(...) (gains per joint, reflex)
  // joint_control.kind stance_force: pressure loops on every valve joint, force and stiffness
  // control in stance (control/stance_control.h); needs both line pressures on every joint.
  std::optional<StanceControlSettings> stance_control;
  bool hold_pose = false;            // standing: no gait, hold `hold_q` (joint targets) instead
  std::vector<double> hold_q;        // [rad] per joint
  // Play this file's joint targets instead of gait -> IK (assemble::scenario_puppet, checked);
  // the gait, paths and solvers are then not used. Past its end the last row is held.
  std::shared_ptr<const puppet::PuppetFile> puppet;
};

class WalkingController {
 public:
  // What this setup needs of `plant` (its valve joints are those that accept no position targets).
  static seam::ControllerNeeds needs(const WalkingControllerSetup& setup, const seam::PlantInterfaces& plant);

  // Checks the setup and the declaration (seam::check_compatible with needs()) and keeps no
  // reference to it: a joint gets position targets when the plant accepts them, else valve
  // duties. InputError naming the joint or key for what does not fit: a joint the plant cannot
  // take commands for, a missing sensor, torque joint control on valve joints (the pipeline makes
  // angle targets, no torque demand), speed events on the tripod. Solves the first pose here, so
  // joint_targets() tells a plant where to start before it is opened.
  WalkingController(WalkingControllerSetup setup, const seam::PlantInterfaces& plant);

  // One control tick; usable as seam::Controller (through std::ref or a lambda).
  void operator()(const seam::Sensors& sensors, seam::Commands& cmd);

  // What it decided this tick, for the recorder; storage allocated once.
  std::span<const double> joint_targets() const { return q_target_; }  // [rad] per joint
  const std::vector<Eigen::Vector3d>& foot_targets() const { return foot_targets_; }  // BC frame per leg
  const std::vector<Eigen::Vector3d>& feet_measured() const { return feet_; }  // FK of measured angles
  bool stance(int leg) const;       // a puppet file's stance column (in stance without one)
  double stance_speed() const;      // [m/s] of the reference (front) leg; 0 when holding a pose or playing a file
  double pep_target(int leg) const;  // [m] x in the BC frame; the nominal PEP for the tripod; NaN playing a file
  std::int64_t ik_off_target() const { return ik_off_; }  // answers whose FK misses by > 0.05 in
  const gait::Gait& gait() const;   // RunError when holding a pose or playing a file
  const puppet::PuppetPlayback* playback() const { return playback_ ? &*playback_ : nullptr; }
  gait::CruseGait* cruse() { return cruse_; }  // nullptr for the tripod and when holding a pose
  const gait::CruseGait* cruse() const { return cruse_; }
  void command_speed(double v);     // [m/s]; InputError for the tripod (its period is fixed)
  std::span<const double> duties() const { return duties_; }  // valve_index order; 0 on position joints
  seam::CommandInterface interface_of(int joint) const { return mode_.at(static_cast<std::size_t>(joint)); }
  const StanceController* stance_control() const { return stance_ ? &*stance_ : nullptr; }  // kind stance_force on valve joints

 private:
  void check_setup(const seam::PlantInterfaces& plant);
  void choose_interfaces(const seam::PlantInterfaces& plant);
  void measure(const seam::Sensors& sensors);
  void plan(double t);
  void play(double t);
  void drive_valves(const seam::Sensors& sensors, seam::Commands& cmd);

  WalkingControllerSetup s_;
  std::unique_ptr<gait::Gait> gait_;
  std::optional<puppet::PuppetPlayback> playback_;
  std::optional<StanceController> stance_;
  std::vector<char> gait_stance_;
  double t_ = 0;  // [s] plant time of the last tick
  gait::CruseGait* cruse_ = nullptr;
  std::vector<dsl::TimelineEvent> timeline_;  // sorted by time
  std::size_t next_event_ = 0;
  std::vector<seam::CommandInterface> mode_;
  bool any_valves_ = false;
  std::vector<double> q_target_, leg_q_, measured_x_, duties_;
  std::vector<Eigen::Vector3d> foot_targets_, feet_;
  VelocityEstimator rates_;  // PD's joint rates, from the angle readings
  std::int64_t step_ = 0, ik_off_ = 0;
};

}  // namespace blaberus::control
