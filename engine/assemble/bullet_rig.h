#pragma once
// A scenario's Bullet plant and everything it runs with: the rigid-body model, the compiled
// pneumatics, the terrain, the sensor model and the seed's ground model at the feet, and the
// initial state (body height for the run mode, precharged muscles from the inverse statics).
#include <memory>
#include <vector>

#include "dsl/scenario.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "sim/bullet_plant.h"
#include "sim/foot_ground_contact.h"
#include "sim/inverse_statics.h"
#include "sim/robot_dynamics.h"
#include "sim/sensor_model.h"
#include "sim/terrain.h"

namespace blaberus::tasks {

struct BulletRig {
  sim::RobotDynamics dynamics;
  pneumatics::PneumaticModel pneumatics;
  sim::Terrain terrain;
  std::unique_ptr<sim::SensorModel> sensors;
  std::vector<sim::FootContactState> foot_state;
  std::vector<sim::GroundPiece> ground;  // the terrain's Bullet shapes as the world takes them
  std::unique_ptr<sim::BulletPlant> plant;
  // Set by place_rig:
  double ground_height = 0;    // body origin height when the feet just touch [m above the ground]
  sim::StaticLoad load;        // what the precharge was computed for
  sim::Precharge precharge;
};

// Checks everything a Bullet run needs before a run folder exists: the robot's segments and
// pneumatics, the terrain, the step and rates. InputError naming the key.
void validate_bullet_rig(const dsl::LoadedScenario& loaded, const model::Model& model);

// Builds the rig with the robot at its zero pose; place_rig then sets the real start.
std::unique_ptr<BulletRig> make_bullet_rig(const dsl::LoadedScenario& loaded, const model::Model& model);

// The start at joint angles q0: the body where the walking mode wants it (held in the air, or
// `drop` above the ground), muscles precharged, plant reset to it.
void place_rig(BulletRig& rig, const dsl::LoadedScenario& loaded, const model::Model& model, const std::vector<double>& q0);

// Physics ticks per control period; InputError at gait.control_rate when not whole.
sim::Ticks control_ticks(const dsl::LoadedScenario& loaded);

}  // namespace blaberus::tasks
