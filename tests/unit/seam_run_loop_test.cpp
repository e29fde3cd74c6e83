#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "seam/mock_plant.h"
#include "seam/run_loop.h"
#include "seam_test_layouts.h"

using namespace blaberus::seam;
using blaberus::seam::testing::robot_v_layout;
using blaberus::seam::testing::three_joint_layout;

namespace {
const Clock kClock = Clock::from_hz(10000);
const Rate kControl = kClock.rate_from_hz("control rate", 1000);

// Holds every joint at a target that ramps with the step number.
Controller ramp() {
  return [](const Sensors& s, Commands& c) {
    for (int j = 0; j < c.joint_count(); ++j) c.set_position(j, 1e-3 * static_cast<double>(s.time.ticks));
  };
}
}  // namespace

TEST(SeamRunLoop, RunsTheWholeDurationAtTheControlRate) {
  MockPlant plant(robot_v_layout(), kClock);
  RunLoop loop(plant, kControl);
  const Rate pwm = kClock.rate_from_hz("PWM rate", 50);
  const Rate window = kClock.rate_from_period("window", 0.060);
  int n_pwm = 0, n_window = 0;
  std::vector<Ticks> times;
  const RunResult r = loop.run({.duration = kClock.ticks("duration", 1.2)}, ramp(), [&](const StepView& v) {
    times.push_back(v.time.ticks);
    n_pwm += pwm.fires_at(v.time.ticks);
    n_window += window.fires_at(v.time.ticks);
  });
  EXPECT_EQ(r.status, RunStatus::Completed) << r.summary();
  EXPECT_EQ(r.steps, 1200);
  EXPECT_EQ(r.end, 12000);
  EXPECT_EQ(n_pwm, 60);
  EXPECT_EQ(n_window, 20);
  ASSERT_EQ(times.size(), 1200u);
  EXPECT_EQ(times[1] - times[0], 10);
  EXPECT_EQ(plant.writes().size(), 1200u);
  EXPECT_EQ(plant.advances().size(), 1200u);
  EXPECT_EQ(plant.safe_state_calls().size(), 1u);  // a clean finish ends safe too
  // The echo: the last reading shows the target commanded one step earlier.
  EXPECT_DOUBLE_EQ(*loop.sensors().joint(5).angle, 1e-3 * 11980);
}

TEST(SeamRunLoop, PartialLastPeriodIsAdvancedExactly) {
  MockPlant plant(three_joint_layout(), kClock);
  RunLoop loop(plant, kControl);
  const RunResult r = loop.run({.duration = 25, .safe_state_at_end = false}, ramp());
  EXPECT_EQ(r.status, RunStatus::Completed);
  EXPECT_EQ(r.steps, 3);
  EXPECT_EQ(plant.now(), 25);
  EXPECT_EQ(plant.advances().back().requested, 5);
  EXPECT_TRUE(plant.safe_state_calls().empty());
}

TEST(SeamRunLoop, StopsAtAnInjectedFaultAndReportsIt) {
  MockPlant plant(robot_v_layout(), kClock);
  plant.inject_fault_at(5055, "pressure line RF.alpha flexor burst");
  RunLoop loop(plant, kControl);
  const RunResult r = loop.run({.duration = 12000}, ramp());
  EXPECT_EQ(r.status, RunStatus::Faulted);
  ASSERT_EQ(r.faults.size(), 1u);
  EXPECT_EQ(r.faults[0].kind, FaultKind::Injected);
  EXPECT_EQ(r.faults[0].time.ticks, 5055);
  EXPECT_DOUBLE_EQ(r.faults[0].time.seconds, 0.5055);
  EXPECT_EQ(r.end, 5055);
  EXPECT_EQ(r.steps, 506);  // ticks 0, 10, ..., 5050
  EXPECT_EQ(plant.advances().size(), 506u);  // nothing after the fault
  EXPECT_EQ(plant.safe_state_calls().size(), 1u);
  EXPECT_NE(r.summary().find("pressure line RF.alpha flexor burst"), std::string::npos) << r.summary();
}

TEST(SeamRunLoop, OutOfRangeDutyFromTheControllerEndsTheRunAsAFault) {
  MockPlant plant(three_joint_layout(), kClock, {.accepts = CommandInterface::ValveDuty});
  RunLoop loop(plant, kControl);
  std::int64_t observed = 0;
  const RunResult r = loop.run(
      {.duration = 1000},
      [](const Sensors& s, Commands& c) {
        const double d = s.time.ticks >= 100 ? 1.2 : 0.5;  // goes bad at step 10
        for (int j = 0; j < c.joint_count(); ++j) c.set_duties(j, {d, 0, 0, d});
      },
      [&](const StepView&) { ++observed; });
  EXPECT_EQ(r.status, RunStatus::Faulted);
  ASSERT_EQ(r.faults.size(), 1u);
  EXPECT_EQ(r.faults[0].kind, FaultKind::OutOfRange);
  EXPECT_EQ(r.faults[0].joint, 0);
  EXPECT_EQ(r.faults[0].time.ticks, 100);
  EXPECT_EQ(r.steps, 11);
  EXPECT_EQ(observed, 11);  // the offending command was still observed (recorded)
  EXPECT_EQ(plant.writes().size(), 10u);
  EXPECT_EQ(plant.now(), 100);
}

TEST(SeamRunLoop, StopFlagInterruptsCleanly) {
  MockPlant plant(three_joint_layout(), kClock);
  RunLoop loop(plant, kControl);
  std::atomic<bool> stop{false};
  const RunResult r = loop.run({.duration = 12000, .stop = &stop}, [&](const Sensors& s, Commands& c) {
    ramp()(s, c);
    if (s.time.ticks == 300) stop = true;  // as the SIGINT handler would
  });
  EXPECT_EQ(r.status, RunStatus::Interrupted);
  EXPECT_EQ(r.steps, 31);
  EXPECT_EQ(r.end, 310);
  EXPECT_TRUE(r.faults.empty());
  EXPECT_EQ(plant.safe_state_calls().size(), 1u);
}

TEST(SeamRunLoop, ControllerExceptionDoesNotEscape) {
  MockPlant plant(three_joint_layout(), kClock);
  RunLoop loop(plant, kControl);
  RunResult r;
  EXPECT_NO_THROW(r = loop.run({.duration = 1000}, [](const Sensors& s, Commands& c) {
    if (s.time.ticks == 50) throw std::runtime_error("IK diverged for RF");
    ramp()(s, c);
  }));
  EXPECT_EQ(r.status, RunStatus::Failed);
  EXPECT_EQ(r.error, "IK diverged for RF");
  EXPECT_EQ(r.end, 50);
  EXPECT_EQ(plant.safe_state_calls().size(), 1u);
}

TEST(SeamRunLoop, AlreadyFaultedPlantDoesNotRun) {
  MockPlant plant(three_joint_layout(), kClock);
  plant.inject_fault_at(0);
  plant.advance(1);
  ASSERT_TRUE(plant.faulted());
  RunLoop loop(plant, kControl);
  const RunResult r = loop.run({.duration = 1000}, ramp());
  EXPECT_EQ(r.status, RunStatus::Faulted);
  EXPECT_EQ(r.steps, 0);
}

TEST(SeamRunLoop, BuffersAreSizedFromThePlantLayout) {
  MockPlant small(three_joint_layout(), kClock);
  MockPlant big(robot_v_layout(), kClock);
  RunLoop a(small, kControl), b(big, kControl);
  EXPECT_EQ(a.commands().joint_count(), 3);
  EXPECT_EQ(a.sensors().foot_count(), 1);
  EXPECT_EQ(b.commands().valve_count(), 96);
  EXPECT_EQ(b.sensors().joint_count(), 24);
}
