// The kinematic plant: ideal tracking, the exact first-order lag, dead time, and the Plant
// interface's refusal of commands it does not accept.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/kinematic_plant.h"
#include "seam/run_loop.h"
#include "test_support.h"

namespace blaberus {
namespace {

using seam::Clock;
using seam::Commands;
using sim::KinematicPlant;
using sim::KinematicPlantOptions;
using seam::Sensors;

seam::PlantLayout two_joints() { return seam::make_layout({{"RF", {"beta", "cf"}}}); }

void command_all(Commands& c, double a, double b) {
  c.set_position(0, a);
  c.set_position(1, b);
}

TEST(KinematicPlant, IdealPlantReachesTheTargetInOneTick) {
  KinematicPlant p(two_joints(), Clock::from_hz(1000));
  Commands c(p.layout());
  command_all(c, 0.3, -0.2);
  p.write(c);
  p.advance(1);
  Sensors s(p.layout());
  p.read(s);
  EXPECT_DOUBLE_EQ(*s.joint(0).angle, 0.3);
  EXPECT_DOUBLE_EQ(*s.joint(1).angle, -0.2);
  EXPECT_NEAR(*s.joint(0).velocity, 300.0, 1e-9);  // 0.3 rad in 1 ms
}

TEST(KinematicPlant, FirstOrderLagFollowsTheExponential) {
  KinematicPlantOptions o;
  o.lag = 0.05;
  o.initial = {0.1, 0.0};
  KinematicPlant p(two_joints(), Clock::from_hz(1000), o);
  Commands c(p.layout());
  command_all(c, 0.5, 0.0);
  p.write(c);
  for (int i = 0; i < 7; ++i) p.advance(5);  // chunked the same as one advance of 35 ticks
  EXPECT_NEAR(p.angle(0), 0.5 + (0.1 - 0.5) * std::exp(-0.035 / 0.05), 1e-12);
  EXPECT_DOUBLE_EQ(p.angle(1), 0.0);
}

TEST(KinematicPlant, DelayHoldsTheOldTargetForTheDeadTime) {
  KinematicPlantOptions o;
  o.delay = 20;
  KinematicPlant p(two_joints(), Clock::from_hz(1000), o);
  Commands c(p.layout());
  command_all(c, 0.0, 0.0);
  p.write(c);
  p.advance(5);
  command_all(c, 1.0, 2.0);
  p.write(c);  // at tick 5: takes effect at tick 25
  p.advance(19);
  EXPECT_DOUBLE_EQ(p.angle(0), 0.0);
  p.advance(1);  // now at tick 25
  p.advance(1);
  EXPECT_DOUBLE_EQ(p.angle(0), 1.0);
  EXPECT_DOUBLE_EQ(p.angle(1), 2.0);
}

TEST(KinematicPlant, AcceptsOnlyPositionTargets) {
  KinematicPlant p(two_joints(), Clock::from_hz(1000));
  const auto valves = seam::ControllerNeeds::uniform("valve controller", p.layout(), seam::CommandInterface::ValveDuty);
  EXPECT_THROW(seam::check_compatible(valves, p.interfaces()), InputError);
  Commands c(p.layout());
  c.set_torque(0, 1.0);
  c.set_position(1, 0.0);
  p.write(c);
  ASSERT_TRUE(p.faulted());
  EXPECT_EQ(p.faults().front().kind, seam::FaultKind::WrongInterface);
}

TEST(KinematicPlant, RunsRobotVsLayoutInTheRunLoop) {
  const auto m = test::robot5();
  KinematicPlant p(seam::layout_of(m), Clock::from_hz(1000));
  EXPECT_EQ(p.layout().joint_count(), 24);
  seam::RunLoop loop(p, p.clock().rate_from_hz("control", 1000));
  const auto r = loop.run({.duration = 100}, [](const Sensors& s, Commands& c) {
    for (int j = 0; j < c.joint_count(); ++j) c.set_position(j, 0.001 * static_cast<double>(s.time.ticks));
  });
  ASSERT_TRUE(r.ok()) << r.summary();
  EXPECT_NEAR(p.angle(23), 0.099, 1e-12);
}

}  // namespace
}  // namespace blaberus
