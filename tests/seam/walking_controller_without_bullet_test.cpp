// Built from the control library and what it depends on (the seam, pneumatics, gait, IK, model,
// DSL), never Bullet: the walking controller drives a mock plant through the seam exactly as it
// drives the Bullet plant or the real robot. links_without_bullet.sh checks the executable.
#include <gtest/gtest.h>

#include "control/walking_controller.h"
#include "pneumatics_test_robot.h"
#include "seam/mock_plant.h"
#include "seam/run_loop.h"

namespace blaberus {
namespace {

TEST(SeamWithoutBullet, TheWalkingControllerHoldsAPoseOnAValvePlant) {
  const auto r = test::pneumatic_robot5();
  const auto clock = seam::Clock::from_hz(1000);
  seam::MockPlant plant(seam::layout_of(r.model), clock, {.name = "valves", .accepts = seam::CommandInterface::ValveDuty});
  control::WalkingControllerSetup s;
  s.model = &r.model;
  s.control_dt = clock.tick_seconds();
  s.pneumatics = &r.pm;
  s.joint_control = control::make_controller({}, true, r.pm);
  s.hold_pose = true;
  s.hold_q = test::mid_rom(r.pm);
  control::WalkingController ctl(std::move(s), plant.interfaces());
  for (int j = 0; j < r.pm.joint_count(); ++j) {
    auto& js = plant.readings().joint(j);
    js.angle = test::mid_rom(r.pm)[static_cast<std::size_t>(j)] - 0.1;  // every joint below its target
    js.velocity = 0.0;
    for (const auto m : {seam::Muscle::Flexor, seam::Muscle::Extensor})  // above the line's reflex minimum
      js.pressure(m) = r.pm.atmosphere + 2.0 * r.pm.lines[static_cast<std::size_t>(2 * j + static_cast<int>(m))].reflex_pressure_gauge + 1e4;
  }
  seam::RunLoop loop(plant, clock.rate_from_ticks("control", 1));
  const auto res = loop.run({.duration = 20, .safe_state_at_end = false}, std::ref(ctl));
  ASSERT_TRUE(res.ok()) << res.summary();
  ASSERT_EQ(plant.writes().size(), 20u);
  const auto& last = plant.writes().back().commands;
  for (int j = 0; j < r.pm.joint_count(); ++j) {
    const auto& d = last.joint(j).duty;
    const bool flexor = r.pm.joints[static_cast<std::size_t>(j)].flexion > 0;
    EXPECT_NEAR(d[flexor ? 0 : 2], 4.0 * 0.1, 1e-12) << "the muscle that turns the joint up fills";
    EXPECT_EQ(d[flexor ? 2 : 0], 0.0);
  }
}

TEST(SeamWithoutBullet, AControllerThatCannotDriveThePlantIsRefusedFromItsDeclaration) {
  const auto r = test::pneumatic_robot5();
  const auto torques = seam::PlantInterfaces::uniform("torques", seam::layout_of(r.model), seam::CommandInterface::Torque,
                                                      seam::JointSensor::Angle, {});
  control::WalkingControllerSetup s;
  s.model = &r.model;
  s.control_dt = 1e-3;
  s.hold_pose = true;
  s.hold_q = test::mid_rom(r.pm);
  EXPECT_THROW(control::WalkingController(std::move(s), torques), InputError);
}

}  // namespace
}  // namespace blaberus
