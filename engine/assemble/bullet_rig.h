#pragma once
// The bullet backend: a scenario's Bullet plant and everything it runs with (the rigid-body
// model, the terrain, the sensor model and the seed's ground model at the feet), its start (body
// height for the run mode, muscles precharged from the inverse statics), and its ground truth
// for the recorder: body pose, line pressures, foot contact, air drawn, segment contacts.
#include <memory>
#include <vector>

#include "assemble/backend.h"
#include "dsl/scenario.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "sim/bullet_plant.h"
#include "sim/foot_ground_contact.h"
#include "sim/inverse_statics.h"
#include "sim/robot_dynamics.h"
#include "sim/sensor_model.h"
#include "sim/terrain.h"

namespace blaberus::assemble {

class BulletRig final : public PlantRig {
 public:
  sim::RobotDynamics dynamics;
  const pneumatics::PneumaticModel* pneumatics = nullptr;  // the run's; null: the plant takes torques only
  sim::Terrain terrain;
  std::unique_ptr<sim::SensorModel> sensors;
  std::vector<sim::GroundPiece> ground;  // the terrain's Bullet shapes as the world takes them
  std::unique_ptr<sim::BulletPlant> bullet;
  dsl::WalkingMode mode = dsl::WalkingMode::Ground;
  // Set by place_rig:
  double ground_height = 0;    // body origin height when the feet just touch [m above the ground]
  sim::StaticLoad load;        // what the precharge was computed for
  sim::Precharge precharge;
  // The start pose's balance (place_rig): the robot's centre of mass, both tripods' stability
  // margins and the inverse statics of standing, body frame; metrics["balance"] and dynamics.json.
  nlohmann::json balance = nlohmann::json::object();
  double settle = 0;  // [s] walking.settle: the torque mean below starts here

  BulletRig(sim::RobotDynamics d, const pneumatics::PneumaticModel* pm, sim::Terrain t);

  seam::Plant& plant() override { return *bullet; }
  const char* label() const override { return "Bullet"; }
  void add_signals(record::SignalRegistry& registry, int decimation) override;
  void set_signals(record::SignalRegistry& registry) const override;
  bool body_in_world() const override { return true; }
  bool feet_meet_ground() const override { return mode != dsl::WalkingMode::Air; }
  double standing_height() const override { return ground_height; }
  double ground_z(double x, double y) const override { return terrain.height(x, y); }
  double air_used_std_litres() const override;
  std::vector<seam::ContactEvent> contact_events() const override { return bullet->contact_events(); }
  void add_metrics(nlohmann::json& metrics) const override;
  const sim::RobotDynamics* robot_dynamics() const override { return &dynamics; }
  const pneumatics::PneumaticModel* pneumatic_model() const override { return pneumatics; }
  void write_files(const record::RunFolder& run) const override;

 private:
  std::vector<record::SignalId> line_p_, contact_, load_, q_true_, qdot_true_;
  std::array<record::SignalId, 6> body_;
  record::SignalId air_;
  // Sum over the joints of |the torque the plant applied| at each logged sample after `settle`
  // (seed 9.5.3: the joint torques of the settled standing robot, summed), and the sample count.
  // Accumulated in set_signals, the one call per logged sample.
  mutable double torque_abs_sum_ = 0;
  mutable long torque_samples_ = 0;
};

// The Bullet world's options a run of these dynamics uses (solver, damping, feet, the seed's
// ground as compliant contacts); benchmarks build their rigid-only worlds from the same.
sim::BulletWorldOptions bullet_world_options(const dsl::DynamicsConfig& d);

// Checks everything a Bullet run needs before a run folder exists: the robot's segments and
// pneumatics, the terrain, the step and rates. InputError naming the key.
void validate_bullet_rig(const dsl::LoadedScenario& loaded, const model::Model& model);

// Builds the rig with the robot at its zero pose; place_rig then sets the real start. `pm`
// (outliving the rig) drives the muscles; null makes a torque-only plant.
std::unique_ptr<BulletRig> make_bullet_rig(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel* pm);

// The start at joint angles q0: the body where the walking mode wants it (held in the air, or
// `drop` above the ground), muscles precharged (when the rig has them and `precharge`; else at
// the atmosphere, as the real robot rests before its air ramp), plant reset to it.
void place_rig(BulletRig& rig, const dsl::LoadedScenario& loaded, const model::Model& model, const std::vector<double>& q0, bool precharge = true);

// Physics ticks per control period; InputError at gait.control_rate when not whole.
seam::Ticks control_ticks(const dsl::LoadedScenario& loaded);

}  // namespace blaberus::assemble
