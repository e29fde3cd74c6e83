// The stance controller's switch (control/stance_control.h) on Robot V standing: a leg the gait
// puts in stance goes to force control when its measured foot reaches the ground under it, not
// while the foot is held high; at every touch-down and lift-off no line's pressure demand steps by
// more than 20 kPa per control period; once the feet are force controlled their normal forces
// carry the robot's weight; inlet and outlet are never asked open together.
#include <gtest/gtest.h>

#include <cmath>

#include "control/stance_control.h"
#include "ik/leg_derivatives.h"
#include "kinematics/forward.h"
#include "model/pose.h"
#include "pneumatics_test_robot.h"
#include "seam/plant_layout.h"

namespace blaberus::control {
namespace {

struct Stand {
  test::PneumaticRobot robot = test::pneumatic_robot5(dsl::ForceModelKind::TonduLopez);
  seam::PlantLayout layout = seam::layout_of(robot.model);
  seam::Sensors sensors{layout};
  seam::Commands cmd{layout};
  std::vector<double> q = model::load_pose(robot.model, test::source_dir() / "scenarios/poses/standing.yaml").joint_vector();
  std::vector<double> duties = std::vector<double>(4 * q.size(), 0.0);
  double t = 0;
  // Angles as given; each line reads the controller's last demand (an ideal pressure loop).
  void read(const std::vector<double>& angles, const StanceController& c) {
    sensors.clear();
    sensors.time.seconds = t;
    for (std::size_t j = 0; j < angles.size(); ++j) {
      auto& js = sensors.joint(static_cast<int>(j));
      js.angle = angles[j];
      js.flexor_pressure = robot.pm.atmosphere + (c.counters().ticks ? c.demands()[2 * j] : 150e3);
      js.extensor_pressure = robot.pm.atmosphere + (c.counters().ticks ? c.demands()[2 * j + 1] : 150e3);
    }
  }
};

TEST(StanceSwitch, TouchesDownOnTheMeasuredFootAndNeverStepsADemandMoreThan20kPa) {
  Stand s;
  StanceControlSettings set;
  set.blend = 0.05;
  StanceController c(s.robot.model, s.robot.pm, set, 1e-3);
  const std::vector<char> tripod_a{1, 0, 1, 0, 1, 0}, tripod_b{0, 1, 0, 1, 0, 1};
  // RM (leg 1) held over 1 in higher than its target for the first 0.4 s.
  const auto& rm = s.robot.model.legs[1];
  const auto cf = static_cast<std::size_t>(rm.first_joint + 2);
  const auto foot_z = [&](const std::vector<double>& q) {
    return kinematics::foot_position(rm, std::span<const double>(q).subspan(static_cast<std::size_t>(rm.first_joint), 4)).z();
  };
  auto raised = s.q;
  raised[cf] += 0.2;  // the CF joint turned the way that lifts the foot
  if (foot_z(raised) < foot_z(s.q)) raised[cf] = s.q[cf] - 0.2;
  ASSERT_GT(foot_z(raised) - foot_z(s.q), 1.0 * 0.0254);
  std::vector<double> previous;
  double largest_step = 0;
  bool rm_forced_while_high = false;
  for (int k = 0; k < 2000; ++k) {
    s.t = k * 1e-3;
    const auto& gait = s.t < 0.3 ? tripod_a : (s.t < 1.2 ? std::vector<char>(6, 1) : tripod_b);
    const auto& angles = s.t < 0.4 ? raised : s.q;
    s.read(angles, c);
    c.step(s.sensors, s.q, gait, s.cmd, s.duties);
    if (!previous.empty())
      for (std::size_t l = 0; l < previous.size(); ++l) largest_step = std::max(largest_step, std::abs(c.demands()[l] - previous[l]));
    previous.assign(c.demands().begin(), c.demands().end());
    if (s.t > 0.3 && s.t < 0.4 && c.stance_weight(1) > 0) rm_forced_while_high = true;
    for (std::size_t v = 0; v < s.duties.size(); v += 2) ASSERT_FALSE(s.duties[v] > 0 && s.duties[v + 1] > 0) << "valve pair " << v / 2;
    if (s.t > 0.2 && s.t < 0.3) {
      // Tripod A touched down (its feet at the ground they plan); B swings.
      EXPECT_EQ(c.stance_weight(0), 1.0);
      EXPECT_EQ(c.stance_weight(1), 0.0);
    }
  }
  EXPECT_FALSE(rm_forced_while_high) << "RM's foot was over 1 in high, yet it went to force control";
  EXPECT_EQ(c.stance_weight(1), 1.0);  // B's stance in the end
  EXPECT_EQ(c.stance_weight(0), 0.0);  // A lifted off at 1.2 s
  EXPECT_GE(c.counters().touchdowns, 6);
  EXPECT_GE(c.counters().liftoffs, 3);
  EXPECT_LE(largest_step, 20e3 + 1e-6);
  EXPECT_LE(c.counters().largest_demand_step, 20e3 + 1e-6);
}

// A foot that lands while the body sags sits "high" against the planned ground; the line
// pressures then hold a ground force, and that is seen instead.
TEST(StanceSwitch, TouchesDownOnTheForceTheLinePressuresImplyWhenTheHeightMissesIt) {
  Stand s;
  const StanceControlSettings set;
  const auto& rm = s.robot.model.legs[1];
  auto raised = s.q;
  const auto cf = static_cast<std::size_t>(rm.first_joint + 2);
  raised[cf] += 0.2;
  const auto foot_z = [&](const std::vector<double>& q) {
    return kinematics::foot_position(rm, std::span<const double>(q).subspan(static_cast<std::size_t>(rm.first_joint), 4)).z();
  };
  if (foot_z(raised) < foot_z(s.q)) raised[cf] = s.q[cf] - 0.2;
  // The pressures that hold 60 N of ground force on RM's raised foot.
  ik::FootDerivatives d;
  ik::foot_derivatives(rm, std::span<const double>(raised).subspan(static_cast<std::size_t>(rm.first_joint), 4), d, false);
  const Eigen::VectorXd tau = -d.J.transpose() * Eigen::Vector3d(0, 0, 60.0);
  std::vector<double> loaded(static_cast<std::size_t>(s.robot.pm.line_count()), 150e3);
  for (int k = 0; k < rm.dof(); ++k) {
    const int j = rm.first_joint + k;
    const auto a = allocate_pair(pair_model(s.robot.pm, j, raised), tau(k), 10.0, PairBox{{0, 0}, {600e3, 600e3}});
    ASSERT_TRUE(a.torque_met) << s.robot.pm.joints[static_cast<std::size_t>(j)].name;
    loaded[2 * static_cast<std::size_t>(j)] = a.gauge[0];
    loaded[2 * static_cast<std::size_t>(j) + 1] = a.gauge[1];
  }
  const std::vector<char> gait{0, 1, 0, 0, 0, 0};  // only RM in stance: no plane of other feet, the planned one
  for (int pass = 0; pass < 2; ++pass) {
    const bool with_load = pass == 1;
    StanceController fresh(s.robot.model, s.robot.pm, set, 1e-3);
    for (int k = 0; k < 20; ++k) {
      s.t = k * 1e-3;
      s.sensors.clear();
      s.sensors.time.seconds = s.t;
      for (std::size_t j = 0; j < raised.size(); ++j) {
        auto& js = s.sensors.joint(static_cast<int>(j));
        js.angle = raised[j];
        js.flexor_pressure = s.robot.pm.atmosphere + (with_load ? loaded[2 * j] : 150e3);
        js.extensor_pressure = s.robot.pm.atmosphere + (with_load ? loaded[2 * j + 1] : 150e3);
      }
      fresh.step(s.sensors, s.q, gait, s.cmd, s.duties);
    }
    if (with_load) {
      EXPECT_EQ(fresh.counters().touchdowns_by_force, 1);
      EXPECT_GT(fresh.stance_weight(1), 0.0);
    } else {
      EXPECT_EQ(fresh.counters().touchdowns, 0) << "a raised foot whose lines hold no load touched down";
    }
  }
}

TEST(StanceSwitch, TheStanceFeetCarryTheWeight) {
  Stand s;
  StanceController c(s.robot.model, s.robot.pm, StanceControlSettings{}, 1e-3);
  const std::vector<char> all(6, 1);
  for (int k = 0; k < 200; ++k) {
    s.t = k * 1e-3;
    s.read(s.q, c);
    c.step(s.sensors, s.q, all, s.cmd, s.duties);
  }
  ASSERT_TRUE(c.body().valid);
  double normal = 0;
  for (const auto& f : c.foot_forces().force) normal += f.dot(c.body().normal);
  // Measured = planned: no posture correction, the normal forces are the weight.
  EXPECT_NEAR(normal, s.robot.model.total_mass * 9.80665, 1e-6 * normal);
}

}  // namespace
}  // namespace blaberus::control
