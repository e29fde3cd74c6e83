// The two test stands behind the Plant seam: one muscle lifting a mass (the actuator test rig)
// and one joint of the robot free on its inertia (the joint step). What their valves do to the
// air and the load, their interlock, and what they refuse.
#include <gtest/gtest.h>

#include <cmath>

#include "pneumatics_test_robot.h"
#include "seam/run_loop.h"
#include "sim/joint_rig_plant.h"
#include "sim/muscle_rig_plant.h"

namespace blaberus::sim {
namespace {

MuscleRigOptions rig_options(const test::PneumaticRobot& r) {
  const auto& pc = *r.cfg.pneumatics;
  MuscleRigOptions o;
  o.muscle = pneumatics::make_muscle_type("dmsp20", pc.muscle_types.at("dmsp20"));
  o.rest_length = 0.3;
  o.gas = {{pc.valves.flow_model, pc.valves.area_flow_coefficient.si, pc.valves.sonic_conductance.si, pc.valves.critical_ratio},
           pc.temperature.si, pc.atmosphere_absolute.si, pc.polytropic_exponent};
  o.timing = {pc.pwm_period.si, pc.valves.open_delay.si, pc.valves.close_delay.si};
  o.supply_absolute = pc.atmosphere_absolute.si + 620e3;  // 90 psi gauge
  o.load = 4.536;
  o.damping = 400;
  o.substep = 1e-4;
  return o;
}

// Runs `plant` for `seconds` with the same duties on joint 0 every millisecond.
seam::RunResult hold_duties(seam::Plant& plant, std::array<double, 4> duties, double seconds) {
  seam::RunLoop loop(plant, plant.clock().rate_from_period("control", 1e-3));
  return loop.run({.duration = plant.clock().ticks("run", seconds), .safe_state_at_end = false},
                  [duties](const seam::Sensors&, seam::Commands& c) { c.set_duties(0, duties); });
}

TEST(MuscleRigPlant, AnOpenInletFillsTheMuscleAndLiftsTheLoadAndTheOutletVentsIt) {
  const auto r = test::pneumatic_robot5();
  MuscleRigPlant rig(rig_options(r));
  const double l0 = rig.length();
  ASSERT_TRUE(hold_duties(rig, {1, 0, 0, 0}, 1.0).ok());
  EXPECT_GT(rig.gauge_pressure(), 0.7 * 620e3) << "filled towards the regulator";
  EXPECT_LT(rig.length(), l0 - 0.02) << "the muscle shortens and lifts the mass";
  seam::Sensors s(rig.layout());
  rig.read(s);
  ASSERT_TRUE(s.joint(0).flexor_pressure.has_value());
  EXPECT_NEAR(*s.joint(0).flexor_pressure - r.pm.atmosphere, rig.gauge_pressure(), 1e-9);
  EXPECT_FALSE(s.joint(0).angle.has_value()) << "the load's position is ground truth, not a sensor";
  const double lifted = rig.length(), filled = rig.gauge_pressure();
  ASSERT_TRUE(hold_duties(rig, {0, 1, 0, 0}, 1.0).ok());
  EXPECT_LT(rig.gauge_pressure(), 0.5 * filled) << "vented";
  EXPECT_GT(rig.length(), lifted + 0.01) << "the mass comes down";
}

TEST(MuscleRigPlant, InletAndOutletTogetherKeepBothClosedAndAnExtensorDutyIsAFault) {
  const auto r = test::pneumatic_robot5();
  MuscleRigPlant rig(rig_options(r));
  ASSERT_TRUE(hold_duties(rig, {1, 1, 0, 0}, 0.1).ok());
  EXPECT_NEAR(rig.gauge_pressure(), 0.0, 1e-6) << "the interlock kept the air out";
  EXPECT_EQ(rig.interlock_conflicts(), 100u);  // one per write, every millisecond
  MuscleRigPlant other(rig_options(r));
  const auto res = hold_duties(other, {0, 0, 1, 0}, 0.01);
  EXPECT_EQ(res.status, seam::RunStatus::Faulted);
  ASSERT_FALSE(res.faults.empty());
  EXPECT_NE(res.faults.front().message.find("extensor"), std::string::npos) << res.faults.front().message;
}

TEST(JointRigPlant, TheFlexorTurnsTheFreeJointItsWayAndTheStopsHold) {
  const auto r = test::pneumatic_robot5();
  const int j = 4;  // RF.cf
  JointRigOptions o;
  o.joint = j;
  o.initial_q = test::mid_rom(r.pm);
  o.pneumatic = {dsl::ValveModelKind::Averaged, 5e-4};
  JointRigPlant rig(r.pm, seam::layout_of(r.model), o);
  const double q0 = rig.angle();
  const auto& act = r.pm.joints[static_cast<std::size_t>(j)];
  seam::RunLoop loop(rig, rig.clock().rate_from_period("control", 1e-2));
  const auto res = loop.run({.duration = rig.clock().ticks("run", 1.0), .safe_state_at_end = false},
                            [](const seam::Sensors&, seam::Commands& c) {
                              for (int k = 0; k < c.joint_count(); ++k) c.set_duties(k, {0, 0, 0, 0});
                              c.set_duties(j, {1, 0, 0, 1});  // flexor fills, extensor vents
                            });
  ASSERT_TRUE(res.ok()) << res.summary();
  EXPECT_GT(act.flexion * (rig.angle() - q0), 0.05) << "turned the way the flexor turns it";
  EXPECT_GE(rig.angle(), act.rom_min - 1e-12);
  EXPECT_LE(rig.angle(), act.rom_max + 1e-12);
  seam::Sensors s(rig.layout());
  rig.read(s);
  EXPECT_EQ(*s.joint(j).angle, rig.angle());
  EXPECT_EQ(*s.joint(0).angle, o.initial_q[0]) << "the other joints are clamped";
  EXPECT_GT(*s.joint(j).flexor_pressure, *s.joint(j).extensor_pressure);
  o.joint = 99;
  EXPECT_THROW(JointRigPlant(r.pm, seam::layout_of(r.model), o), InputError);
}

TEST(JointRigPlant, WithNoFreeJointEveryJointStaysWhereItStartsWhileTheLinesFill) {
  const auto r = test::pneumatic_robot5();
  const int j = 4;  // RF.cf: its flexor fills, its extensor vents, as above
  JointRigOptions o;
  o.joint = -1;
  o.initial_q = test::mid_rom(r.pm);
  o.initial_gauge.assign(static_cast<std::size_t>(r.pm.line_count()), 200e3);
  o.pneumatic = {dsl::ValveModelKind::Averaged, 5e-4};
  JointRigPlant rig(r.pm, seam::layout_of(r.model), o);
  EXPECT_TRUE(std::isnan(rig.angle()));
  EXPECT_TRUE(std::isnan(rig.pneumatic_torque()));
  seam::RunLoop loop(rig, rig.clock().rate_from_period("control", 1e-2));
  const auto res = loop.run({.duration = rig.clock().ticks("run", 0.2), .safe_state_at_end = false},
                            [](const seam::Sensors&, seam::Commands& c) {
                              for (int k = 0; k < c.joint_count(); ++k) c.set_duties(k, {0, 0, 0, 0});
                              c.set_duties(j, {1, 0, 0, 1});
                            });
  ASSERT_TRUE(res.ok()) << res.summary();
  seam::Sensors s(rig.layout());
  rig.read(s);
  for (int k = 0; k < s.joint_count(); ++k) EXPECT_EQ(*s.joint(k).angle, o.initial_q[static_cast<std::size_t>(k)]) << "joint " << k << " moved";
  const double atm = r.pm.atmosphere;
  EXPECT_GT(*s.joint(j).flexor_pressure - atm, 300e3) << "the blocked flexor filled";
  EXPECT_LT(*s.joint(j).extensor_pressure - atm, 50e3) << "the blocked extensor vented";
  EXPECT_NEAR(*s.joint(0).flexor_pressure - atm, 200e3, 1e-6) << "a closed, blocked line keeps its pressure";
  o.joint = -2;
  EXPECT_THROW(JointRigPlant(r.pm, seam::layout_of(r.model), o), InputError);
}

}  // namespace
}  // namespace blaberus::sim
