// The walking controller on each kind of plant: valve duties in [0, 1] that push each joint
// towards its target with the sign joint_control documents, the tensioning reflex, sensor gaps,
// position targets on the kinematic plant (the same run as simulate_gait), a held pose, and the
// errors for a plant it cannot drive.
#include <gtest/gtest.h>

#include <functional>

#include "control/walking_controller.h"
#include "pneumatics_test_robot.h"
#include "sim/kinematic_plant.h"
#include "sim/mock_plant.h"
#include "sim/run_loop.h"
#include "tasks/gait_sim.h"
#include "tasks/ik_support.h"
#include "tasks/pneumatic_setup.h"
#include "tasks/task.h"

namespace blaberus {
namespace {

using control::WalkingController;
using control::WalkingControllerSetup;
using sim::CommandInterface;

const sim::Clock kClock = sim::Clock::from_hz(1000);

sim::MockPlantOptions valves_only() { return {.name = "valves", .accepts = CommandInterface::ValveDuty}; }

WalkingControllerSetup hold_setup(const test::PneumaticRobot& r, dsl::JointControlConfig cfg = {}, bool reflex = false) {
  WalkingControllerSetup s;
  s.model = &r.model;
  s.control_dt = kClock.tick_seconds();
  s.pneumatics = &r.pm;
  s.joint_control = control::make_controller(cfg, reflex, r.pm);
  s.hold_pose = true;
  s.hold_q = test::mid_rom(r.pm);
  return s;
}

// Every joint at `q`, every line comfortably above its reflex pressure.
void set_readings(sim::MockPlant& plant, const pneumatics::PneumaticModel& pm, const std::vector<double>& q) {
  for (int j = 0; j < pm.joint_count(); ++j) {
    auto& js = plant.readings().joint(j);
    js.angle = q[static_cast<std::size_t>(j)];
    js.velocity = 0.0;
    for (const auto m : {sim::Muscle::Flexor, sim::Muscle::Extensor})
      js.pressure(m) = pm.atmosphere + 2.0 * pm.lines[static_cast<std::size_t>(2 * j + static_cast<int>(m))].reflex_pressure_gauge + 1e4;
  }
}

struct Tick {
  sim::Sensors sensors;
  sim::Commands cmd;
  explicit Tick(const sim::Plant& p) : sensors(p.layout()), cmd(p.layout()) {}
  void run(sim::MockPlant& plant, WalkingController& ctl) {
    plant.read(sensors);
    ctl(sensors, cmd);
    plant.write(cmd);
  }
};

std::array<double, 4> duties_of(const sim::Commands& cmd, int j) { return cmd.joint(j).duty; }

TEST(WalkingController, OnAValvePlantWritesDutiesInRangeThatPushEachJointTowardsItsTarget) {
  const auto r = test::pneumatic_robot5();
  sim::MockPlant plant(sim::layout_of(r.model), kClock, valves_only());
  WalkingController ctl(hold_setup(r), plant);
  auto q = test::mid_rom(r.pm);
  for (auto& v : q) v -= 0.1;  // every joint below its target
  set_readings(plant, r.pm, q);
  Tick tick(plant);
  tick.run(plant, ctl);
  ASSERT_FALSE(plant.faulted()) << plant.faults().front().message;  // the plant validated every duty
  for (int j = 0; j < r.pm.joint_count(); ++j) {
    const std::string jn = r.pm.joints[static_cast<std::size_t>(j)].name;
    ASSERT_EQ(tick.cmd.joint(j).mode, CommandInterface::ValveDuty) << jn;
    EXPECT_EQ(ctl.interface_of(j), CommandInterface::ValveDuty);
    const auto d = duties_of(tick.cmd, j);
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(d[k], 0.0) << jn;
      EXPECT_LE(d[k], 1.0) << jn;
      EXPECT_EQ(ctl.duties()[static_cast<std::size_t>(sim::valve_index(j, sim::Muscle(k / 2), sim::Valve(k % 2)))], d[k]);
    }
    // Towards larger angles: the flexor fills when it turns the joint that way, else the extensor.
    const bool flexor = r.pm.joints[static_cast<std::size_t>(j)].flexion > 0;
    const double expected = 4.0 * 0.1;  // kp * error, above the deadband
    EXPECT_NEAR(d[flexor ? 0 : 2], expected, 1e-12) << jn << " inlet";
    EXPECT_NEAR(d[flexor ? 3 : 1], expected, 1e-12) << jn << " antagonist outlet";
    EXPECT_EQ(d[flexor ? 2 : 0], 0.0) << jn;
    EXPECT_EQ(d[flexor ? 1 : 3], 0.0) << jn;
  }
}

TEST(WalkingController, TheReflexOpensTheInletOfALineBelowItsMinimumPressure) {
  const auto r = test::pneumatic_robot5();
  sim::MockPlant plant(sim::layout_of(r.model), kClock, valves_only());
  WalkingController ctl(hold_setup(r, {}, true), plant);
  const auto q = test::mid_rom(r.pm);
  set_readings(plant, r.pm, q);  // every joint at its target: no demand
  const int j = 3;
  const double p_min = r.pm.lines[2 * j].reflex_pressure_gauge;
  ASSERT_GT(p_min, 0.0);
  plant.readings().joint(j).flexor_pressure = r.pm.atmosphere + 0.5 * p_min;
  Tick tick(plant);
  tick.run(plant, ctl);
  ASSERT_FALSE(plant.faulted());
  const auto d = duties_of(tick.cmd, j);
  EXPECT_NEAR(d[0], std::min(1.0, 5.0 * 0.5), 1e-12);  // reflex_gain * relative deficit
  EXPECT_EQ(d[1], 0.0);
  EXPECT_EQ(d[2], 0.0);
  EXPECT_EQ(d[3], 0.0);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(duties_of(tick.cmd, j + 1)[k], 0.0);  // lines above their minimum
}

TEST(WalkingController, MissingReadingsDisableTheReflexOrCloseTheValvesWithoutCrashing) {
  const auto r = test::pneumatic_robot5();
  sim::MockPlant plant(sim::layout_of(r.model), kClock, valves_only());
  WalkingController ctl(hold_setup(r, {}, true), plant);
  set_readings(plant, r.pm, test::mid_rom(r.pm));
  const int j = 3;
  plant.readings().joint(j).flexor_pressure.reset();
  plant.readings().joint(j).extensor_pressure = r.pm.atmosphere;  // far below its minimum
  plant.readings().joint(j + 1).angle.reset();
  Tick tick(plant);
  tick.run(plant, ctl);
  ASSERT_FALSE(plant.faulted());
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(duties_of(tick.cmd, j)[k], 0.0) << "reflex off on a joint with a missing line pressure";
    EXPECT_EQ(duties_of(tick.cmd, j + 1)[k], 0.0) << "no angle: valves closed";
  }
  // A plant that measures nothing at all still gets valid commands.
  for (auto& js : plant.readings().joints()) js = {};
  tick.run(plant, ctl);
  EXPECT_FALSE(plant.faulted());
}

TEST(WalkingController, WithoutAVelocityReadingPdUsesTheBackwardDifferenceOfAngles) {
  const auto r = test::pneumatic_robot5();
  sim::MockPlant plant(sim::layout_of(r.model), kClock, valves_only());
  dsl::JointControlConfig cfg;
  cfg.kind = dsl::JointControlKind::PD;
  cfg.gains.kp.si = 0.0;
  cfg.gains.kd.si = 0.5;
  WalkingController ctl(hold_setup(r, cfg), plant);
  auto q = test::mid_rom(r.pm);
  set_readings(plant, r.pm, q);
  for (auto& js : plant.readings().joints()) js.velocity.reset();
  Tick tick(plant);
  tick.run(plant, ctl);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(duties_of(tick.cmd, 0)[k], 0.0);  // no previous angle: at rest
  plant.advance(10);                                                       // 10 ms later ...
  plant.readings().joint(0).angle = q[0] + 0.01;                           // ... it moved at 1 rad/s
  tick.run(plant, ctl);
  const bool flexor = r.pm.joints[0].flexion > 0;
  EXPECT_NEAR(duties_of(tick.cmd, 0)[flexor ? 2 : 0], 0.5, 1e-9);  // braking: -kd * qdot
}

TEST(WalkingController, HoldsTheGivenPoseOnTheKinematicPlant) {
  const auto r = test::pneumatic_robot5();
  auto setup = hold_setup(r);
  setup.pneumatics = nullptr;  // position targets need no pneumatics
  for (std::size_t j = 0; j < setup.hold_q.size(); ++j) setup.hold_q[j] += 0.01 * static_cast<double>(j % 3);
  const auto hold = setup.hold_q;
  sim::KinematicPlant plant(sim::layout_of(r.model), kClock);
  WalkingController ctl(std::move(setup), plant);
  sim::RunLoop loop(plant, kClock.rate_from_ticks("control", 1));
  const auto res = loop.run({.duration = 50}, std::ref(ctl));
  ASSERT_TRUE(res.ok()) << res.summary();
  for (int j = 0; j < r.model.joint_count(); ++j) {
    EXPECT_EQ(plant.angle(j), hold[static_cast<std::size_t>(j)]);
    EXPECT_EQ(ctl.joint_targets()[static_cast<std::size_t>(j)], hold[static_cast<std::size_t>(j)]);
    EXPECT_EQ(loop.commands().joint(j).mode, CommandInterface::Position);
  }
  EXPECT_EQ(ctl.cruse(), nullptr);
  EXPECT_THROW((void)ctl.gait(), RunError);
  EXPECT_THROW(ctl.command_speed(0.1), InputError);
  EXPECT_TRUE(ctl.stance(0));
}

dsl::LoadedScenario scenario(const std::string& file, const std::vector<std::string>& sets) {
  std::vector<dsl::Override> o;
  for (const auto& s : sets) o.push_back(dsl::parse_override(s));
  return dsl::load_scenario(test::source_dir() / "scenarios" / file, o);
}

WalkingControllerSetup gait_setup(const dsl::LoadedScenario& l, const model::Model& m, const tasks::GaitPlan& plan) {
  WalkingControllerSetup s;
  s.model = &m;
  s.paths = plan.paths;
  s.pep_ranges = plan.pep_ranges;
  s.gait = &l.scenario.gait;
  s.initial_phases = tasks::initial_phases(l.scenario);
  for (const auto& leg : m.legs) s.solvers.push_back(tasks::make_leg_solver(l, m, leg, l.scenario.ik.method));
  s.control_dt = 1.0 / l.scenario.gait.control_rate.si;
  return s;
}

TEST(WalkingController, OnTheKinematicPlantWritesPositionsAndReproducesSimulateGait) {
  const auto l = scenario("gait_cruse.yaml", {"gait.duration=3 s", "gait.timeline=[{at: 1 s, speed: 8 in/s}]"});
  const auto m = tasks::compile_and_validate(l);
  const auto plan = tasks::plan_gait(l, m);
  const auto ref = tasks::simulate_gait(l, m, plan);
  ASSERT_TRUE(ref.run.ok()) << ref.run.summary();

  const auto clock = sim::Clock::from_hz(l.scenario.gait.control_rate.si);
  WalkingController ctl(gait_setup(l, m, plan), sim::KinematicPlant(sim::layout_of(m), clock));
  sim::KinematicPlantOptions po;
  po.lag = l.scenario.gait.plant.lag.si;
  po.initial.assign(ctl.joint_targets().begin(), ctl.joint_targets().end());
  sim::KinematicPlant plant(sim::layout_of(m), clock, po);
  sim::RunLoop loop(plant, clock.rate_from_ticks("control", 1));
  const std::int64_t decimation = clock.rate_from_hz("log", l.scenario.gait.log_rate.si).period();
  std::vector<std::vector<Eigen::Vector3d>> target(6), foot(6);
  bool positions = true;
  const auto res = loop.run({.duration = clock.ticks("d", l.scenario.gait.duration.si)}, std::ref(ctl), [&](const sim::StepView& v) {
    for (const auto& c : v.commands.joints()) positions = positions && c.mode == CommandInterface::Position;
    if (v.step % decimation != 0) return;
    for (std::size_t leg = 0; leg < 6; ++leg) {
      target[leg].push_back(ctl.foot_targets()[leg]);
      foot[leg].push_back(ctl.feet_measured()[leg]);
    }
  });
  ASSERT_TRUE(res.ok()) << res.summary();
  EXPECT_TRUE(positions);
  for (std::size_t leg = 0; leg < 6; ++leg) {
    ASSERT_EQ(target[leg].size(), ref.target[leg].size());
    for (std::size_t k = 0; k < target[leg].size(); ++k) {
      ASSERT_EQ(target[leg][k], ref.target[leg][k]) << "leg " << leg << " sample " << k;
      ASSERT_EQ(foot[leg][k], ref.foot[leg][k]) << "leg " << leg << " sample " << k;
    }
  }
  EXPECT_EQ(ctl.gait().events().size(), ref.events.size());
  EXPECT_EQ(ctl.ik_off_target(), ref.ik_off_target);
  ASSERT_NE(ctl.cruse(), nullptr);
  EXPECT_NEAR(ctl.cruse()->commanded_speed(), 8 * 0.0254, 1e-12);  // the timeline event was applied
}

TEST(WalkingController, WalksOnAValvePlantThatMeasuresOnlyAngles) {
  const auto l = scenario("gait_tripod.yaml", {"gait.duration=0.2 s"});
  const auto m = tasks::compile_and_validate(l);
  const auto plan = tasks::plan_gait(l, m);
  const auto pm = tasks::scenario_pneumatics(l, m, false);
  auto setup = gait_setup(l, m, plan);
  setup.pneumatics = &pm;
  setup.joint_control = control::make_controller(l.scenario.joint_control, true, pm);
  const auto clock = sim::Clock::from_hz(l.scenario.gait.control_rate.si);
  sim::MockPlant plant(sim::layout_of(m), clock, valves_only());
  WalkingController ctl(std::move(setup), plant);
  EXPECT_THROW(ctl.command_speed(0.1), InputError);  // the tripod's period is fixed
  sim::RunLoop loop(plant, clock.rate_from_ticks("control", 1));
  const auto res = loop.run({.duration = clock.ticks("d", 0.2)}, std::ref(ctl));
  ASSERT_TRUE(res.ok()) << res.summary();  // a bad duty would have faulted the plant
  ASSERT_FALSE(plant.writes().empty());
  for (const auto& c : plant.writes().back().commands.joints()) EXPECT_EQ(c.mode, CommandInterface::ValveDuty);
  double sum = 0;
  for (double d : ctl.duties()) sum += d;
  EXPECT_GT(sum, 0.0);  // the mock's joints stay at 0 rad, away from the gait's targets
}

TEST(WalkingController, APlantAcceptingNeitherInterfaceOnAJointIsAnInputErrorNamingIt) {
  const auto r = test::pneumatic_robot5();
  const auto layout = sim::layout_of(r.model);
  sim::MockPlant plant(layout, kClock);
  plant.set_accepts(7, CommandInterface::Torque);
  try {
    WalkingController ctl(hold_setup(r), plant);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joint " + layout.joint_name(7)), std::string::npos) << e.what();
  }
  sim::MockPlant valves(layout, kClock, valves_only());
  auto no_air = hold_setup(r);
  no_air.pneumatics = nullptr;
  try {
    WalkingController ctl(std::move(no_air), valves);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pneumatics"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(layout.joint_name(0)), std::string::npos) << e.what();
  }
  dsl::JointControlConfig torque;
  torque.kind = dsl::JointControlKind::Torque;
  EXPECT_THROW((void)WalkingController(hold_setup(r, torque), valves), InputError);
}

}  // namespace
}  // namespace blaberus
