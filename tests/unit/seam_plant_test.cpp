#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "seam/mock_plant.h"
#include "seam_test_layouts.h"

using namespace blaberus::seam;
using blaberus::seam::testing::robot_v_layout;
using blaberus::seam::testing::three_joint_layout;

namespace {
const Clock kClock = Clock::from_hz(10000);

void all_positions(Commands& c, double q) {
  for (int j = 0; j < c.joint_count(); ++j) c.set_position(j, q);
}
void all_duties(Commands& c, double d) {
  for (int j = 0; j < c.joint_count(); ++j) c.set_duties(j, {d, d, d, d});
}
}  // namespace

TEST(SeamPlant, InterfaceMismatchIsRefusedNamingTheJoint) {
  MockPlant plant(robot_v_layout(), kClock, {.name = "kinematic", .accepts = CommandInterface::Position});
  const auto ctrl = ControllerNeeds::uniform("tripod+P", plant.layout(), CommandInterface::ValveDuty);
  try {
    check_compatible(ctrl, plant.interfaces());
    FAIL() << "expected InputError";
  } catch (const blaberus::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "controller 'tripod+P' commands valve duties but plant 'kinematic' accepts only position targets "
              "on joint RF.gamma (and 23 more joints)");
  }
}

TEST(SeamPlant, MismatchOnOneJointNamesThatJoint) {
  MockPlant plant(robot_v_layout(), kClock, {.name = "bullet", .accepts = CommandInterface::ValveDuty});
  plant.set_accepts(plant.layout().find_joint("LM.cf"), CommandInterface::Torque);
  const auto ctrl = ControllerNeeds::uniform("tripod+P", plant.layout(), CommandInterface::ValveDuty);
  try {
    check_compatible(ctrl, plant.interfaces());
    FAIL() << "expected InputError";
  } catch (const blaberus::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "controller 'tripod+P' commands valve duties but plant 'bullet' accepts only torques on joint LM.cf");
  }
}

TEST(SeamPlant, CompatibleWhenAnyProducedInterfaceIsAccepted) {
  MockPlant plant(three_joint_layout(), kClock, {.accepts = CommandInterface::ValveDuty});
  EXPECT_NO_THROW(check_compatible(ControllerNeeds::uniform("pd", plant.layout(),
                                                            CommandInterface::Position | CommandInterface::ValveDuty),
                                   plant.interfaces()));
  EXPECT_THROW(check_compatible(ControllerNeeds{"short", {CommandInterface::ValveDuty}, {}, {}}, plant.interfaces()), blaberus::InputError);
}

TEST(SeamPlant, WrongInterfaceAtWriteIsAFaultAndNothingIsForwarded) {
  MockPlant plant(three_joint_layout(), kClock, {.name = "kinematic"});
  Commands c(plant.layout());
  all_positions(c, 0.1);
  c.set_duties(2, {0.5, 0, 0, 0.5});
  plant.write(c);
  ASSERT_TRUE(plant.faulted());
  EXPECT_EQ(plant.faults()[0].kind, FaultKind::WrongInterface);
  EXPECT_EQ(plant.faults()[0].joint, 2);
  EXPECT_EQ(plant.faults()[0].message,
            "plant 'kinematic' accepts only position targets on joint RR.ft but was sent valve duties");
  EXPECT_TRUE(plant.writes().empty());
}

TEST(SeamPlant, DutyOutOfRangeIsAFault) {
  MockPlant plant(three_joint_layout(), kClock, {.accepts = CommandInterface::ValveDuty});
  Commands c(plant.layout());
  all_duties(c, 0.5);
  c.set_duty(1, Muscle::Extensor, Valve::Outlet, 1.5);
  plant.write(c);
  ASSERT_EQ(plant.faults().size(), 1u);
  EXPECT_EQ(plant.faults()[0].kind, FaultKind::OutOfRange);
  EXPECT_EQ(plant.faults()[0].joint, 1);
  EXPECT_EQ(plant.faults()[0].message, "valve duty 1.5 for RR.cf.extensor.outlet is outside [0, 1]");
  EXPECT_TRUE(plant.writes().empty());
}

TEST(SeamPlant, NegativeDutyAndNaNAreFaults) {
  MockPlant plant(three_joint_layout(), kClock, {.accepts = CommandInterface::ValveDuty | CommandInterface::Position});
  Commands c(plant.layout());
  all_duties(c, 0.0);
  c.set_duty(0, Muscle::Flexor, Valve::Inlet, -0.01);
  plant.write(c);
  ASSERT_TRUE(plant.faulted());
  EXPECT_EQ(plant.faults()[0].kind, FaultKind::OutOfRange);

  plant.reset();
  all_duties(c, 0.0);
  c.set_position(2, std::nan(""));
  plant.write(c);
  ASSERT_TRUE(plant.faulted());
  EXPECT_EQ(plant.faults()[0].kind, FaultKind::NotFinite);
  EXPECT_EQ(plant.faults()[0].message, "position target for joint RR.ft is nan");
}

TEST(SeamPlant, UncommandedJointIsAFault) {
  MockPlant plant(three_joint_layout(), kClock);
  Commands c(plant.layout());
  c.set_position(0, 0.0);
  plant.write(c);
  ASSERT_TRUE(plant.faulted());
  EXPECT_EQ(plant.faults()[0].kind, FaultKind::MissingCommand);
  EXPECT_EQ(plant.faults()[0].joint, 1);
}

TEST(SeamPlant, CommandsFromAnotherLayoutAreAFault) {
  MockPlant plant(robot_v_layout(), kClock);
  Commands c(three_joint_layout());
  all_positions(c, 0.0);
  plant.write(c);
  ASSERT_TRUE(plant.faulted());
  EXPECT_EQ(plant.faults()[0].kind, FaultKind::LayoutMismatch);
}

TEST(SeamPlant, FaultedPlantRefusesAdvanceUntilReset) {
  MockPlant plant(three_joint_layout(), kClock, {.accepts = CommandInterface::ValveDuty});
  Commands c(plant.layout());
  all_duties(c, 2.0);
  plant.write(c);
  ASSERT_TRUE(plant.faulted());
  EXPECT_THROW(plant.advance(10), blaberus::RunError);
  EXPECT_THROW(plant.write(c), blaberus::RunError);
  Sensors s(plant.layout());
  EXPECT_NO_THROW(plant.read(s));  // readings stay available for diagnosis
  plant.reset();
  EXPECT_FALSE(plant.faulted());
  EXPECT_NO_THROW(plant.advance(10));
  EXPECT_EQ(plant.now(), 10);
}

TEST(SeamPlant, MockEchoesPositionTargetsAfterAdvance) {
  MockPlant plant(three_joint_layout(), kClock, {.accepts = CommandInterface::Position | CommandInterface::Torque});
  Commands c(plant.layout());
  all_positions(c, 0.3);
  c.set_torque(1, 2.0);
  Sensors s(plant.layout());
  plant.write(c);
  plant.read(s);
  EXPECT_EQ(s.joint(0).angle, 0.0);  // not yet: the plant has not moved
  plant.advance(10);
  plant.read(s);
  EXPECT_EQ(s.time.ticks, 10);
  EXPECT_DOUBLE_EQ(s.time.seconds, 1e-3);
  EXPECT_EQ(s.joint(0).angle, 0.3);
  EXPECT_EQ(s.joint(1).angle, 0.0);  // torque-driven: the mock does not integrate dynamics
  EXPECT_EQ(s.joint(2).angle, 0.3);
  EXPECT_FALSE(s.joint(0).flexor_pressure.has_value());
  ASSERT_EQ(plant.writes().size(), 1u);
  EXPECT_EQ(plant.writes()[0].at, 0);
  ASSERT_EQ(plant.advances().size(), 1u);
  EXPECT_EQ(plant.advances()[0].requested, 10);
  EXPECT_EQ(plant.read_count(), 2);
}

TEST(SeamPlant, MockInjectsFaultAtTheGivenTick) {
  MockPlant plant(three_joint_layout(), kClock);
  std::vector<Fault> seen;
  plant.on_fault([&](const Fault& f) { seen.push_back(f); });
  plant.inject_fault_at(25, "valve bank 2 lost");
  plant.advance(10);
  plant.advance(10);
  EXPECT_FALSE(plant.faulted());
  plant.advance(10);
  ASSERT_TRUE(plant.faulted());
  EXPECT_EQ(plant.now(), 25);
  EXPECT_EQ(plant.faults()[0].time.ticks, 25);
  EXPECT_EQ(plant.faults()[0].kind, FaultKind::Injected);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].message, "valve bank 2 lost");
}

TEST(SeamPlant, SafeStateUsesConfiguredModeAndLatchesWrites) {
  MockPlant plant(three_joint_layout(), kClock);
  Commands c(plant.layout());
  all_positions(c, 0.0);
  plant.set_safe_mode(SafeStateMode::Vent);
  plant.safe_state();
  ASSERT_EQ(plant.safe_state_calls().size(), 1u);
  EXPECT_EQ(plant.safe_state_calls()[0], SafeStateMode::Vent);
  EXPECT_TRUE(plant.in_safe_state());
  EXPECT_THROW(plant.write(c), blaberus::RunError);
  plant.reset();
  EXPECT_NO_THROW(plant.write(c));
}

TEST(SeamPlant, ReadDropsReadingsThePlantDidNotDeclare) {
  MockPlant plant(three_joint_layout(), kClock,
                  {.name = "angles only", .measures = JointSensor::Angle, .feet = FootSensor::Contact});
  for (int j = 0; j < 3; ++j) {
    plant.readings().joint(j).velocity = 1.0;
    plant.readings().joint(j).flexor_pressure = 2e5;
  }
  plant.readings().foot(0).contact = true;
  plant.readings().foot(0).force = 50.0;
  Sensors s(plant.layout());
  plant.read(s);
  for (int j = 0; j < 3; ++j) {
    EXPECT_TRUE(s.joint(j).angle.has_value());
    EXPECT_FALSE(s.joint(j).velocity.has_value()) << "undeclared: a controller must not come to rely on it";
    EXPECT_FALSE(s.joint(j).flexor_pressure.has_value());
  }
  EXPECT_EQ(s.foot(0).contact, true);
  EXPECT_FALSE(s.foot(0).force.has_value());
  EXPECT_EQ(plant.measures(0), JointSensorSet(JointSensor::Angle));
}

TEST(SeamPlant, AMissingSensorIsRefusedNamingItAndTheJoint) {
  MockPlant plant(robot_v_layout(), kClock,
                  {.name = "hardware", .accepts = CommandInterface::ValveDuty, .measures = JointSensor::Angle, .feet = FootSensor::Contact});
  auto needs = ControllerNeeds::uniform("reflex", plant.layout(), CommandInterface::ValveDuty, JointSensor::Angle | kLinePressures);
  try {
    check_compatible(needs, plant.interfaces());
    FAIL() << "expected InputError";
  } catch (const blaberus::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "controller 'reflex' reads angle, flexor line pressure and extensor line pressure but plant 'hardware' does not "
              "measure flexor line pressure and extensor line pressure on joint RF.gamma (and 23 more joints)");
  }
  needs.reads.assign(needs.reads.size(), JointSensor::Angle);
  EXPECT_NO_THROW(check_compatible(needs, plant.interfaces()));
  needs.feet.assign(6, FootSensor::Force);
  EXPECT_THROW(check_compatible(needs, plant.interfaces()), blaberus::InputError);
}

