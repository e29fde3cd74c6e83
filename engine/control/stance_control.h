#pragma once
// Force and stiffness control in stance, position tracking in swing, and the switch between them
// (the seed's closing finding, 10.4 and 10.7: "during stance the control problem is one of force or
// stiffness, not joint angle tracking"). Every joint is driven through pressure demands:
//
//   swing leg:   torque = kp_sw (q_d - q) - kd_sw qdot, stiffness = the swing stiffness
//                (q_d: the gait -> IK targets, as the position controller tracks them)
//   stance leg:  torque = -J^T f + kp_st (q_d - q) - kd_st qdot, stiffness = the stance stiffness
//                (f: the ground force this foot should carry, control/stance_forces.h: the weight
//                and a posture correction of height, roll and pitch, shared over the stance feet)
//   the pair:    the two line pressures for that torque and stiffness (control/pair_allocation.h;
//                torque first, a shortfall counted), between the reflex minimum and the supply
//   each line:   the pressure loop (control/pressure_loop.h) on the measured line pressure.
//
// Posture from what Robot V measures: the plane through the stance feet by forward kinematics of
// the measured angles gives height, roll and pitch (no IMU, no ground truth); the target is the same
// plane through the planned (IK target) feet. The rates are backward differences through a low pass.
//
// The switch, per leg: swing -> stance when the gait has put the leg in stance and either the
// foot's measured height above the plane through the other force-controlled stance feet (or, with
// fewer than three of them, the planned ground under the gait's stance feet) is within
// `touchdown_height`, or the ground force on the foot that the joint torques imply exceeds
// `touchdown_force` (the torques from the measured line pressures at the measured angles through
// the pair model, turned into a foot force by the leg's Jacobian: f = -(J J^T)^-1 J tau). The
// height alone misses a foot that lands while the body sags or tilts (the plane it is measured
// against is then wrong); the force alone misses a light touch. Never a contact sensor or the
// simulator. Stance -> swing on the gait's lift-off. Either way the leg's torque and stiffness
// demands blend linearly over `blend`, and no line's pressure demand moves more than
// `max_demand_step` per control period (a slew limit on top of the blend, counted when it acts).
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "control/pair_allocation.h"
#include "control/pressure_loop.h"
#include "control/stance_forces.h"
#include "control/velocity_estimator.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "seam/commands.h"
#include "seam/interfaces.h"
#include "seam/sensors.h"

namespace blaberus::control {

struct PhaseGains {
  double kp = 20;         // [N m/rad]
  double kd = 0.3;        // [N m s/rad]
  double stiffness = 5;   // [N m/rad] demanded of the pair
};

struct StanceControlSettings {
  PressureLoopSettings loop;
  PhaseGains swing{20, 0.3, 5}, stance{30, 0.5, 15};
  double height_gain = 2000, height_damping = 100;   // [N/m], [N s/m]
  double attitude_gain = 150, attitude_damping = 8;  // [N m/rad], [N m s/rad]
  DistributionSettings distribution;
  double blend = 0.05;              // [s]
  double max_demand_step = 20e3;    // [Pa] per control period
  double touchdown_height = 0.0076; // [m]
  double touchdown_force = 20;      // [N] ground force on the foot, estimated from the line pressures
  double max_gauge = 0;             // [Pa] highest demand; 0: the supply's
  bool reflex = true;               // the tensioning reflex's minimum as the lowest demand
  double velocity_cutoff = 25;      // [Hz]
  double gravity = 9.80665;
  PairTolerance tolerance;
};

// The counters a run reports (walking_metrics.json stance_control).
struct StanceControlCounters {
  std::int64_t ticks = 0;
  std::int64_t torque_shortfalls = 0;     // joint-ticks whose torque demand the pair could not meet
  std::int64_t stiffness_shortfalls = 0;  // joint-ticks whose stiffness demand it could not meet
  std::int64_t touchdowns = 0, liftoffs = 0;
  std::int64_t touchdowns_by_height = 0, touchdowns_by_force = 0;  // which sign saw it first
  std::int64_t limited_steps = 0;         // line-ticks the slew limit cut
  std::int64_t distribution_unmet = 0;    // ticks the stance feet could not give the wanted wrench
  std::int64_t no_body_estimate = 0;      // ticks with fewer than three stance feet to see the body by
  double largest_demand_step = 0;         // [Pa] between two ticks, any line
};

class StanceController {
 public:
  // `model` and `pm` outlive it.
  StanceController(const model::Model& model, const pneumatics::PneumaticModel& pm, StanceControlSettings s, double control_dt);

  // What it needs of a plant: valve duties, angles and both line pressures on every joint.
  static seam::ControllerNeeds needs(const seam::PlantLayout& layout);

  // One control tick. q_target: per joint [rad]; gait_stance: per leg, what the gait commands.
  // Writes every joint's four duties to cmd and to `duties` (valve_index order).
  void step(const seam::Sensors& sensors, std::span<const double> q_target, std::span<const char> gait_stance, seam::Commands& cmd,
            std::span<double> duties);

  double stance_weight(int leg) const { return w_.at(static_cast<std::size_t>(leg)); }  // 0 swing .. 1 stance
  std::span<const double> demands() const { return demand_; }  // [Pa, gauge] per line, this tick
  const BodyEstimate& body() const { return body_; }
  const FootForces& foot_forces() const { return forces_; }
  const StanceControlCounters& counters() const { return n_; }
  const StanceControlSettings& settings() const { return s_; }
  double mass() const { return mass_; }

 private:
  void measure(const seam::Sensors& sensors, std::span<const double> q_target);
  void switch_phases(std::span<const char> gait_stance);
  void leg_demands(int leg, std::span<const double> q_target);

  const model::Model* model_;
  const pneumatics::PneumaticModel* pm_;
  StanceControlSettings s_;
  double dt_;
  PressureLoop loop_;
  VelocityEstimator rates_;
  VelocityEstimator pressure_rates_;  // per line [Pa/s], from successive readings (the loop's lead needs them)
  double mass_ = 0;
  double foot_ground_force(int leg, const Eigen::Vector3d& normal) const;

  std::vector<double> q_, qdot_, demand_, torque_, stiffness_, p_gauge_;
  std::vector<char> have_q_, force_mode_, target_stance_;
  std::vector<double> w_;  // per leg, blend weight towards stance
  std::vector<Eigen::Vector3d> feet_, target_feet_;
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
  BodyEstimate body_, target_body_;
  double height_rate_ = 0, roll_rate_ = 0, pitch_rate_ = 0, last_t_ = 0;
  bool primed_ = false, first_ = true;
  FootForces forces_;
  StanceControlCounters n_;
};

}  // namespace blaberus::control
