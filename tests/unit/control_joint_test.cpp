// Joint control: demand to four duties, the tensioning reflex, and closed-loop tracking.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/joint_control.h"
#include "pneumatics/system.h"
#include "pneumatics_test_robot.h"

namespace blaberus::control {
namespace {

using dsl::JointControlKind;

TEST(JointDuties, PositiveDemandFillsTheFlexorAndVentsTheExtensor) {
  EXPECT_EQ(joint_duties(0.4, 1.0, 0.02), (std::array<double, 4>{0.4, 0.0, 0.0, 0.4}));
  EXPECT_EQ(joint_duties(-0.4, 1.0, 0.02), (std::array<double, 4>{0.0, 0.4, 0.4, 0.0}));
  EXPECT_EQ(joint_duties(0.4, -1.0, 0.02), (std::array<double, 4>{0.0, 0.4, 0.4, 0.0}));  // mirrored joint
  EXPECT_EQ(joint_duties(3.0, 1.0, 0.02), (std::array<double, 4>{1.0, 0.0, 0.0, 1.0}));   // saturates
  EXPECT_EQ(joint_duties(0.01, 1.0, 0.02), (std::array<double, 4>{0.0, 0.0, 0.0, 0.0}));  // deadband
}

TEST(JointDuties, NeverAsksInletAndOutletOfALineTogether) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int i = 0; i < 10000; ++i) {
    auto d = joint_duties(u(rng), i % 2 ? 1.0 : -1.0, 0.02);
    const double p[2] = {std::abs(u(rng)) * 1e5, std::abs(u(rng)) * 1e5};
    const double pmin[2] = {2e5, 2e5};
    apply_reflex(d, p, pmin, 5.0);
    EXPECT_FALSE(d[0] > 0 && d[1] > 0);
    EXPECT_FALSE(d[2] > 0 && d[3] > 0);
    for (double x : d) EXPECT_TRUE(x >= 0 && x <= 1);
  }
}

TEST(Demand, PPdAndTorque) {
  const Gains g{4.0, 0.5, 0.2};
  const JointDemand d{0.3, 2.0};
  const JointFeedback f{0.1, 1.0, 1.5, {0, 0}};
  EXPECT_DOUBLE_EQ(joint_demand(JointControlKind::P, g, d, f), 4.0 * 0.2);
  EXPECT_DOUBLE_EQ(joint_demand(JointControlKind::PD, g, d, f), 4.0 * 0.2 - 0.5 * 1.0);
  EXPECT_DOUBLE_EQ(joint_demand(JointControlKind::Torque, g, d, f), 0.2 * (2.0 - 1.5));
}

TEST(Reflex, BelowTheMinimumTheOutletClosesAndTheInletOpens) {
  std::array<double, 4> d{0.0, 0.8, 0.8, 0.0};  // controller vents the flexor, fills the extensor
  const double p[2] = {1e5, 3e5}, pmin[2] = {2e5, 2e5};
  apply_reflex(d, p, pmin, 5.0);
  EXPECT_EQ(d[1], 0.0);          // flexor outlet held shut
  EXPECT_EQ(d[0], 1.0);          // and refilled: 5 * (2e5 - 1e5) / 2e5 = 2.5 -> 1
  EXPECT_EQ(d[2], 0.8);          // the extensor, above its minimum, as commanded
  EXPECT_EQ(d[3], 0.0);
}

TEST(Controller, PerJointGainsAndUnknownJoints) {
  const auto r = test::pneumatic_robot5();
  dsl::JointControlConfig cfg;
  cfg.joint_gains["RF.cf"].kp = {9.0};
  const auto c = make_controller(cfg, true, r.pm);
  EXPECT_EQ(c.gains[3].kp, 9.0);
  EXPECT_EQ(c.gains[4].kp, 4.0);
  cfg.joint_gains["RF.xx"].kp = {1.0};
  EXPECT_THROW((void)make_controller(cfg, true, r.pm), InputError);
}

// A joint under P control with its pair and the full pneumatics converges to its demand.
double settle_error(dsl::ValveModelKind model, bool reflex) {
  const auto r = test::pneumatic_robot5();
  const auto& pm = r.pm;
  dsl::JointControlConfig cfg;
  const auto ctl = make_controller(cfg, reflex, pm);
  auto q = test::mid_rom(pm);
  std::vector<double> qdot(q.size(), 0.0), tau(q.size()), duties(static_cast<std::size_t>(pm.valve_count()));
  auto s = pneumatics::initial_state(pm, q);
  std::vector<JointDemand> dem(q.size());
  std::vector<JointFeedback> fb(q.size());
  for (std::size_t j = 0; j < q.size(); ++j) dem[j].angle = q[j];
  const std::size_t j = 3;  // RF.cf, 0..50 deg
  dem[j].angle = q[j] + 0.2;
  const pneumatics::PneumaticOptions opt{model, model == dsl::ValveModelKind::Switching ? 1e-4 : 5e-4};
  const double dt = 1e-3;
  for (int k = 0; k < 2000; ++k) {
    if (k % 10 == 0) {
      pneumatics::joint_torques(pm, s, q, tau);
      for (std::size_t i = 0; i < q.size(); ++i)
        fb[i] = {q[i], qdot[i], tau[i], {pneumatics::line_gauge_pressure(pm, s, static_cast<int>(2 * i)), pneumatics::line_gauge_pressure(pm, s, static_cast<int>(2 * i + 1))}};
      compute_duties(pm, ctl, dem, fb, duties);
      pneumatics::set_duties(pm, s, duties);
    }
    std::vector<double> qd(q.size(), 0.0);
    qd[j] = qdot[j];
    pneumatics::advance(pm, opt, s, q, qd, dt, tau);
    qdot[j] += (tau[j] - 0.4 * qdot[j]) / 4e-3 * dt;
    q[j] += qdot[j] * dt;
  }
  EXPECT_EQ(s.interlock_conflicts, 0u);  // the mapping never asks for both
  return std::abs(q[j] - dem[j].angle);
}

TEST(ClosedLoop, PControlSettlesNearTheDemand) {
  for (const auto model : {dsl::ValveModelKind::Averaged, dsl::ValveModelKind::Switching})
    for (const bool reflex : {false, true}) EXPECT_LT(settle_error(model, reflex), 0.03) << dsl::enum_name(model) << " reflex " << reflex;
}

}  // namespace
}  // namespace blaberus::control
