// The walking controller on each kind of plant: valve duties in [0, 1] that push each joint
// towards its target with the sign joint_control documents, the tensioning reflex, sensor gaps,
// position targets on the kinematic plant (the same run as the gait task's ControllerRun), a held
// pose, and the errors for a plant it cannot drive or whose sensors it lacks, raised from the
// plant's declaration before any plant exists.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "assemble/controller_run.h"
#include "assemble/controller_setup.h"
#include "assemble/scenario_pneumatics.h"
#include "control/walking_controller.h"
#include "pneumatics_test_robot.h"
#include "record/signal_scheme.h"
#include "seam/mock_plant.h"
#include "seam/run_loop.h"
#include "sim/kinematic_plant.h"
#include "tasks/task.h"

namespace blaberus {
namespace {

using control::WalkingController;
using control::WalkingControllerSetup;
using seam::CommandInterface;

const seam::Clock kClock = seam::Clock::from_hz(1000);

seam::MockPlantOptions valves_only() { return {.name = "valves", .accepts = CommandInterface::ValveDuty}; }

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
void set_readings(seam::MockPlant& plant, const pneumatics::PneumaticModel& pm, const std::vector<double>& q) {
  for (int j = 0; j < pm.joint_count(); ++j) {
    auto& js = plant.readings().joint(j);
    js.angle = q[static_cast<std::size_t>(j)];
    js.velocity = 0.0;
    for (const auto m : {seam::Muscle::Flexor, seam::Muscle::Extensor})
      js.pressure(m) = pm.atmosphere + 2.0 * pm.lines[static_cast<std::size_t>(2 * j + static_cast<int>(m))].reflex_pressure_gauge + 1e4;
  }
}

struct Tick {
  seam::Sensors sensors;
  seam::Commands cmd;
  explicit Tick(const seam::Plant& p) : sensors(p.layout()), cmd(p.layout()) {}
  void run(seam::MockPlant& plant, WalkingController& ctl) {
    plant.read(sensors);
    ctl(sensors, cmd);
    plant.write(cmd);
  }
};

std::array<double, 4> duties_of(const seam::Commands& cmd, int j) { return cmd.joint(j).duty; }

TEST(WalkingController, OnAValvePlantWritesDutiesInRangeThatPushEachJointTowardsItsTarget) {
  const auto r = test::pneumatic_robot5();
  seam::MockPlant plant(seam::layout_of(r.model), kClock, valves_only());
  WalkingController ctl(hold_setup(r), plant.interfaces());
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
      EXPECT_EQ(ctl.duties()[static_cast<std::size_t>(seam::valve_index(j, seam::Muscle(k / 2), seam::Valve(k % 2)))], d[k]);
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
  seam::MockPlant plant(seam::layout_of(r.model), kClock, valves_only());
  WalkingController ctl(hold_setup(r, {}, true), plant.interfaces());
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
  seam::MockPlant plant(seam::layout_of(r.model), kClock, valves_only());
  WalkingController ctl(hold_setup(r, {}, true), plant.interfaces());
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

TEST(WalkingController, PdUsesTheFilteredBackwardDifferenceOfAngles) {
  const auto r = test::pneumatic_robot5();
  seam::MockPlant plant(seam::layout_of(r.model), kClock, valves_only());
  dsl::JointControlConfig cfg;
  cfg.kind = dsl::JointControlKind::PD;
  cfg.gains.kp.si = 0.0;
  cfg.gains.kd.si = 0.5;
  WalkingController ctl(hold_setup(r, cfg), plant.interfaces());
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
  // Braking: -kd * qdot, qdot the 1 rad/s difference through one 10 ms step of the 25 Hz low pass.
  EXPECT_NEAR(duties_of(tick.cmd, 0)[flexor ? 2 : 0], 0.5 * -std::expm1(-2 * std::numbers::pi * 25 * 0.01), 1e-9);
}

TEST(WalkingController, HoldsTheGivenPoseOnTheKinematicPlant) {
  const auto r = test::pneumatic_robot5();
  auto setup = hold_setup(r);
  setup.pneumatics = nullptr;  // position targets need no pneumatics
  for (std::size_t j = 0; j < setup.hold_q.size(); ++j) setup.hold_q[j] += 0.01 * static_cast<double>(j % 3);
  const auto hold = setup.hold_q;
  sim::KinematicPlant plant(seam::layout_of(r.model), kClock);
  WalkingController ctl(std::move(setup), plant.interfaces());
  seam::RunLoop loop(plant, kClock.rate_from_ticks("control", 1));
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

WalkingControllerSetup gait_setup(const dsl::LoadedScenario& l, const model::Model& m, const assemble::GaitPlan& plan,
                                  const pneumatics::PneumaticModel* pm = nullptr) {
  return assemble::walking_controller_setup(l, m, plan, pm, 1.0 / l.scenario.gait.control_rate.si, {});
}

TEST(WalkingController, OnTheKinematicPlantWritesPositionsAndReproducesTheGaitTasksRun) {
  const auto l = scenario("gait_cruse.yaml", {"gait.duration=3 s", "gait.timeline=[{at: 1 s, speed: 8 in/s}]"});
  const auto m = tasks::compile_and_validate(l);
  const auto plan = assemble::plan_gait(l, m);
  // The reference: the gait task's assembly of the same scenario, its foot signals kept in memory.
  record::SignalRegistry registry;
  const int decimation = static_cast<int>(std::llround(l.scenario.gait.control_rate.si / l.scenario.gait.log_rate.si));
  assemble::ControllerRun ref(l, m, plan, registry, {.log_decimation = decimation, .keep = {"leg.**"}});
  const auto ref_result = ref.run({.duration = l.scenario.gait.duration.si, .duration_key = "gait.duration"});
  ASSERT_TRUE(ref_result.ok()) << ref_result.summary();

  // The same controller by hand on a kinematic plant started where it wants to be.
  const auto clock = seam::Clock::from_hz(l.scenario.gait.control_rate.si);
  WalkingController ctl(gait_setup(l, m, plan), sim::KinematicPlant::declaration(seam::layout_of(m)));
  sim::KinematicPlantOptions po;
  po.lag = l.scenario.gait.plant.lag.si;
  po.initial.assign(ctl.joint_targets().begin(), ctl.joint_targets().end());
  sim::KinematicPlant plant(seam::layout_of(m), clock, po);
  seam::RunLoop loop(plant, clock.rate_from_ticks("control", 1));
  std::vector<std::vector<Eigen::Vector3d>> target(6), foot(6);
  bool positions = true;
  const auto res = loop.run({.duration = clock.ticks("d", l.scenario.gait.duration.si)}, std::ref(ctl), [&](const seam::StepView& v) {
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
    const std::string& name = m.legs[leg].name;
    for (int i = 0; i < 3; ++i) {
      const std::string axis(1, "xyz"[i]);
      const auto* tcol = ref.memory().find(record::leg_signal(name, "target." + axis));
      const auto* fcol = ref.memory().find(record::leg_signal(name, "foot." + axis));
      ASSERT_NE(tcol, nullptr);
      ASSERT_NE(fcol, nullptr);
      ASSERT_EQ(target[leg].size(), tcol->size());
      for (std::size_t k = 0; k < target[leg].size(); ++k) {
        ASSERT_EQ(target[leg][k](i), tcol->v[k]) << name << " sample " << k;
        ASSERT_EQ(foot[leg][k](i), fcol->v[k]) << name << " sample " << k;
      }
    }
  }
  EXPECT_EQ(ctl.gait().events().size(), ref.controller().gait().events().size());
  EXPECT_EQ(ctl.ik_off_target(), ref.controller().ik_off_target());
  ASSERT_NE(ctl.cruse(), nullptr);
  EXPECT_NEAR(ctl.cruse()->commanded_speed(), 8 * 0.0254, 1e-12);  // the timeline event was applied
}

TEST(WalkingController, WalksOnAValvePlantThatMeasuresOnlyAnglesOnceTheReflexIsOff) {
  const auto l = scenario("gait_tripod.yaml", {"gait.duration=0.2 s"});
  const auto m = tasks::compile_and_validate(l);
  const auto plan = assemble::plan_gait(l, m);
  const auto pm = assemble::scenario_pneumatics(l, m, false);
  auto angles_only = valves_only();
  angles_only.measures = seam::JointSensor::Angle;
  const auto clock = seam::Clock::from_hz(l.scenario.gait.control_rate.si);
  seam::MockPlant plant(seam::layout_of(m), clock, angles_only);
  // The tensioning reflex reads line pressures this plant does not have: refused up front.
  auto with_reflex = gait_setup(l, m, plan, &pm);
  with_reflex.joint_control = control::make_controller(l.scenario.joint_control, true, pm);
  try {
    WalkingController ctl(std::move(with_reflex), plant.interfaces());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line pressure"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("joint RF.gamma"), std::string::npos) << e.what();
  }
  auto setup = gait_setup(l, m, plan, &pm);
  setup.joint_control = control::make_controller(l.scenario.joint_control, false, pm);
  WalkingController ctl(std::move(setup), plant.interfaces());
  EXPECT_THROW(ctl.command_speed(0.1), InputError);  // the tripod's period is fixed
  seam::RunLoop loop(plant, clock.rate_from_ticks("control", 1));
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
  const auto layout = seam::layout_of(r.model);
  seam::MockPlant plant(layout, kClock);
  plant.set_accepts(7, CommandInterface::Torque);
  try {
    WalkingController ctl(hold_setup(r), plant.interfaces());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joint " + layout.joint_name(7)), std::string::npos) << e.what();
  }
  seam::MockPlant valves(layout, kClock, valves_only());
  auto no_air = hold_setup(r);
  no_air.pneumatics = nullptr;
  try {
    WalkingController ctl(std::move(no_air), valves.interfaces());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pneumatics"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(layout.joint_name(0)), std::string::npos) << e.what();
  }
  dsl::JointControlConfig torque;
  torque.kind = dsl::JointControlKind::Torque;
  EXPECT_THROW((void)WalkingController(hold_setup(r, torque), valves.interfaces()), InputError);
}

TEST(WalkingController, APlantWithoutAngleSensorsIsRefusedBeforeItRuns) {
  const auto r = test::pneumatic_robot5();
  auto blind = valves_only();
  blind.measures = seam::kLinePressures;
  seam::MockPlant plant(seam::layout_of(r.model), kClock, blind);
  try {
    WalkingController ctl(hold_setup(r), plant.interfaces());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "controller 'walking controller' reads angle but plant 'valves' does not measure angle on joint RF.gamma (and 23 more joints)");
  }
  EXPECT_TRUE(plant.writes().empty());
}

}  // namespace
}  // namespace blaberus
