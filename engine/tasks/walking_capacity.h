#pragma once
// Seed 10.4 in ground walking: are the actuators strong enough while the robot walks, not only
// standing? At logged poses after settling, per joint, the static torque the feet on the ground
// need (inverse statics with the measured angles, the body level, the whole weight on the feet
// in contact) against the most the muscle pair gives at the supply pressure at that pose.
#include <nlohmann/json.hpp>

#include "analysis/walking_trace.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "sim/robot_dynamics.h"

namespace blaberus::tasks {

// Poses at most this far apart are checked [s] (a cycle of 1.2 s gets 24).
inline constexpr double kWalkingCapacityStep = 0.05;

// {"what", "poses", "joints": [{joint, peak_use, peak_needed_Nm, at_s}], "short", "worst_joint",
// "worst_use"}; {"reason"} when no pose after settling has a foot on the ground.
nlohmann::json walking_capacity(const model::Model& model, const sim::RobotDynamics& rd, const pneumatics::PneumaticModel& pm,
                                const analysis::WalkingTrace& tr, double gravity);

}  // namespace blaberus::tasks
