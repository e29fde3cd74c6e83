#pragma once
// The standing pose of the rigid-only yardsticks (BM_RigidOnlyStandingBullet, BM_RigidOnlyMuJoCo):
// ground_walking_tripod's own start, as a run sets it up (assemble::ControllerRun: the walking
// controller's first joint targets, the body level), with the body lowered from its drop to where
// the lowest foot just touches, and the joint torques that hold it there. Mid-range joints (BM_RigidOnlyBullet) put the front feet several
// centimetres above the others, and that robot rocks on its middle and rear feet instead of
// standing.
#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

#include "assemble/bullet_rig.h"
#include "assemble/controller_run.h"
#include "assemble/gait_plan.h"
#include "record/signal_scheme.h"
#include "sim/inverse_statics.h"
#include "tasks/task.h"

namespace blaberus::bench {

struct StandingStart {
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();  // feet just touching (Bullet's foot spheres)
  std::vector<double> q;                                   // model order [rad]
  // The torques that hold the robot at q on all six feet (sim::static_load, the inverse statics
  // the run's precharge uses), added to the PD: with the PD alone (40 N m/rad) the loaded middle
  // and rear joints give 0.1-0.2 rad and the body squats 3-4 cm in the first second.
  std::vector<double> hold;                                // model order [N m]
};

inline const dsl::LoadedScenario& standing_scenario() {
  static const dsl::LoadedScenario s = dsl::load_scenario(std::filesystem::path(BLABERUS_SOURCE_DIR) / "scenarios" / "ground_walking_tripod.yaml");
  return s;
}

inline const StandingStart& standing_start() {
  static const StandingStart s = [] {
    const auto& loaded = standing_scenario();
    const auto model = tasks::compile_and_validate(loaded);
    const auto plan = assemble::plan_gait(loaded, model);
    record::SignalRegistry registry;
    assemble::ControllerRun run(loaded, model, plan, registry, assemble::RecordingOptions{});
    const auto& rig = dynamic_cast<assemble::BulletRig&>(run.rig());
    const auto& world = rig.bullet->world();
    StandingStart r;
    r.body = world.body_pose();
    r.body.translation().z() = rig.ground_height;
    for (int j = 0; j < model.joint_count(); ++j) r.q.push_back(world.q(j));
    r.hold = sim::static_load(model, rig.dynamics, r.q, std::vector<char>(model.legs.size(), 1), 1.0, loaded.scenario.dynamics.gravity.si).torque;
    return r;
  }();
  return s;
}

}  // namespace blaberus::bench
