#include <gtest/gtest.h>

#include <set>

#include "common/errors.h"
#include "seam/commands.h"
#include "seam/sensors.h"
#include "seam_test_layouts.h"

using namespace blaberus::seam;
using blaberus::seam::testing::robot_v_layout;
using blaberus::seam::testing::three_joint_layout;

TEST(SeamLayout, ValveOrderIsJointMajorThenMuscleThenValve) {
  static_assert(valve_index(0, Muscle::Flexor, Valve::Inlet) == 0);
  static_assert(valve_index(0, Muscle::Flexor, Valve::Outlet) == 1);
  static_assert(valve_index(0, Muscle::Extensor, Valve::Inlet) == 2);
  static_assert(valve_index(0, Muscle::Extensor, Valve::Outlet) == 3);
  static_assert(valve_index(1, Muscle::Flexor, Valve::Inlet) == 4);
  for (int i = 0; i < 40; ++i) {
    const ValveRef r = valve_ref(i);
    EXPECT_EQ(valve_index(r.joint, r.muscle, r.valve), i);
  }
}

TEST(SeamLayout, RobotVHas24JointsAnd96UniquelyNamedValves) {
  const PlantLayout l = robot_v_layout();
  EXPECT_EQ(l.joint_count(), 24);
  EXPECT_EQ(l.leg_count(), 6);
  EXPECT_EQ(l.valve_count(), 96);
  std::set<std::string> names;
  for (int v = 0; v < l.valve_count(); ++v) names.insert(l.valve_name(v));
  EXPECT_EQ(names.size(), 96u);
  EXPECT_EQ(l.valve_name(l.valve(l.find_joint("RF.alpha"), Muscle::Extensor, Valve::Outlet)),
            "RF.alpha.extensor.outlet");
  EXPECT_EQ(l.joints[l.find_joint("LR.ft")].leg_index, l.find_leg("LR"));
  EXPECT_EQ(l.find_joint("RR.alpha"), -1);  // the rear leg has no alpha joint
  EXPECT_THROW((void)l.valve_name(96), std::out_of_range);
}

TEST(SeamLayout, ArraysAreSizedFromA3JointLayout) {
  const PlantLayout l = three_joint_layout();
  Commands c(l);
  Sensors s(l);
  EXPECT_EQ(l.valve_count(), 12);
  EXPECT_EQ(c.joint_count(), 3);
  EXPECT_EQ(c.valve_count(), 12);
  EXPECT_EQ(s.joint_count(), 3);
  EXPECT_EQ(s.foot_count(), 1);
  EXPECT_THROW(c.set_position(3, 0.0), std::out_of_range);
}

TEST(SeamLayout, ArraysAreSizedFromA24JointLayout) {
  const PlantLayout l = robot_v_layout();
  Commands c(l);
  Sensors s(l);
  EXPECT_EQ(c.joint_count(), 24);
  EXPECT_EQ(c.valve_count(), 96);
  EXPECT_EQ(s.joint_count(), 24);
  EXPECT_EQ(s.foot_count(), 6);
}

TEST(SeamLayout, DuplicateJointNamesAreAnInputError) {
  try {
    (void)make_layout({{"RF", {"beta", "beta"}}});
    FAIL() << "expected InputError";
  } catch (const blaberus::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'RF.beta' appears twice"), std::string::npos) << e.what();
  }
}

TEST(SeamLayout, DutiesAreAddressableByFlatValveIndex) {
  const PlantLayout l = three_joint_layout();
  Commands c(l);
  c.set_duty(1, Muscle::Extensor, Valve::Inlet, 0.25);
  EXPECT_EQ(c.joint(1).mode, CommandInterface::ValveDuty);
  EXPECT_DOUBLE_EQ(c.duty(valve_index(1, Muscle::Extensor, Valve::Inlet)), 0.25);
  EXPECT_DOUBLE_EQ(c.duty(valve_index(1, Muscle::Flexor, Valve::Inlet)), 0.0);
  c.clear();
  EXPECT_FALSE(c.joint(1).mode.has_value());
}

TEST(SeamLayout, SensorFieldsStartAbsentAndClearKeepsSizes) {
  Sensors s(robot_v_layout());
  EXPECT_FALSE(s.joint(0).angle.has_value());
  s.joint(3).pressure(Muscle::Extensor) = 4.0e5;
  s.foot(2).contact = true;
  EXPECT_EQ(s.joint(3).extensor_pressure, 4.0e5);
  s.clear();
  EXPECT_FALSE(s.joint(3).extensor_pressure.has_value());
  EXPECT_FALSE(s.foot(2).contact.has_value());
  EXPECT_EQ(s.joint_count(), 24);
}

TEST(SeamLayout, InterfaceSetDescribesItself) {
  EXPECT_EQ(InterfaceSet(CommandInterface::Position).str(), "position targets");
  EXPECT_EQ((CommandInterface::Position | CommandInterface::ValveDuty).str(), "position targets or valve duties");
  EXPECT_EQ(InterfaceSet().str(), "nothing");
  EXPECT_TRUE(InterfaceSet::all().contains(CommandInterface::Torque));
  EXPECT_TRUE((InterfaceSet(CommandInterface::Torque) & CommandInterface::Position).empty());
}
