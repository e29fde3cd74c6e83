#pragma once
// The muscle pressures a run starts with at joint angles q0, as walking.initial.precharge says:
// none, a uniform gauge pressure, or the inverse statics of the pose under gravity (the legs'
// weight in the air, the share of the body's on the feet otherwise). The Bullet plant starts
// there; on the real robot the air ramps (hardware.pressurisation) bring the lines there.
#include <vector>

#include "dsl/scenario.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "sim/inverse_statics.h"
#include "sim/robot_dynamics.h"

namespace blaberus::assemble {

struct StartPrecharge {
  std::vector<double> gauge;  // per pressure line [Pa]; empty for `none`
  sim::StaticLoad load;       // inverse_statics only
  sim::Precharge precharge;   // inverse_statics only
};

StartPrecharge start_precharge(const dsl::LoadedScenario& loaded, const model::Model& model, const sim::RobotDynamics& dynamics,
                               const pneumatics::PneumaticModel& pm, const std::vector<double>& q0);

}  // namespace blaberus::assemble
