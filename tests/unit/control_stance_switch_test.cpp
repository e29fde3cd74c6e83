// The stance controller's switch (control/stance_control.h) on Robot V standing: a leg the gait
// puts in stance goes to force control when its measured foot reaches the ground under it, not
// while the foot is held high; at every touch-down and lift-off no line's pressure demand steps by
// more than 20 kPa per control period; once the feet are force controlled their normal forces
// carry the robot's weight; inlet and outlet are never asked open together.
#include <gtest/gtest.h>

#include <cmath>

#include "control/stance_control.h"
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
