#pragma once
// Inverse statics: the joint torques that hold a pose under gravity with the feet carrying the
// weight, and the muscle pressures that make those torques, so a run can start precharged and a
// drop start lands standing instead of collapsing while the valves catch up.
#include <Eigen/Core>
#include <vector>

#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "sim/robot_dynamics.h"

namespace blaberus::sim {

struct StaticLoad {
  std::vector<double> foot_force;  // per leg, vertical [N]
  std::vector<double> torque;      // per joint, what the actuators must supply [N m]
};

// The body level at the origin, joints at q; `load_share` of the weight m g rests on the feet in
// `on_ground` (the rest on a support). Foot forces: the least-squares share that balances force
// and both tipping moments, none negative.
StaticLoad static_load(const model::Model& model, const RobotDynamics& rd, const std::vector<double>& q,
                       const std::vector<char>& on_ground, double load_share, double gravity);

struct Precharge {
  std::vector<double> gauge;        // per pressure line [Pa]
  std::vector<double> torque_error; // per joint: what the pressures miss the demand by [N m]
};

// Per joint, the antagonistic pair around `base_gauge`: the side that turns the joint the way the
// torque demands is raised and the other lowered, until eq. 44 gives that torque (bisection; a
// demand beyond the muscles' reach leaves a torque error). Two passes catch muscles spanning two joints.
Precharge precharge_pressures(const pneumatics::PneumaticModel& pm, const std::vector<double>& q, const std::vector<double>& torque,
                              double base_gauge);

}  // namespace blaberus::sim
