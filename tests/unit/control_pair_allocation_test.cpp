// The antagonistic pair's torque and stiffness allocation (control/pair_allocation.h) on Robot V's
// joints: the affine model matches the pneumatic model's own torque, a feasible demand is met
// exactly, and when both cannot be met the torque comes first (and a torque beyond the box is
// reported short, with the pressures at the box's strongest corner).
#include <gtest/gtest.h>

#include <cmath>

#include "control/pair_allocation.h"
#include "pneumatics/system.h"
#include "pneumatics_test_robot.h"

namespace blaberus::control {
namespace {

TEST(PairModel, AgreesWithTheTorqueOfThePneumaticModel) {
  const auto robot = test::pneumatic_robot5(dsl::ForceModelKind::TonduLopez, test::without_buckling);
  const auto& pm = robot.pm;
  const auto q = test::mid_rom(pm);
  for (int j = 0; j < pm.joint_count(); j += 5) {
    const auto model = pair_model(pm, j, q);
    std::vector<double> gauge(static_cast<std::size_t>(pm.line_count()), 0.0);
    gauge[2 * j] = 300e3;
    gauge[2 * j + 1] = 200e3;
    auto s = pneumatics::initial_state(pm, q, gauge);
    std::vector<double> tau(q.size());
    pneumatics::joint_torques(pm, s, q, tau);
    EXPECT_NEAR(model.torque(300e3, 200e3), tau[j], 1e-6 + 1e-6 * std::abs(tau[j])) << pm.joints[j].name;
    // Co-contraction stiffens: raising both lines raises the restoring stiffness.
    EXPECT_GT(model.stiffness(400e3, 400e3), model.stiffness(100e3, 100e3)) << pm.joints[j].name;
  }
}

TEST(PairAllocation, MeetsAFeasibleTorqueAndStiffnessExactly) {
  const auto robot = test::pneumatic_robot5(dsl::ForceModelKind::TonduLopez);
  const auto& pm = robot.pm;
  const auto q = test::mid_rom(pm);
  const int j = 3;  // RF.cf
  const auto m = pair_model(pm, j, q);
  // A demand made from pressures inside the box is met by those pressures.
  const double pf = 260e3, pe = 180e3;
  const PairBox box{{50e3, 50e3}, {500e3, 500e3}};
  const auto a = allocate_pair(m, m.torque(pf, pe), m.stiffness(pf, pe), box);
  EXPECT_TRUE(a.torque_met);
  EXPECT_TRUE(a.stiffness_met);
  EXPECT_NEAR(a.gauge[0], pf, 1.0);
  EXPECT_NEAR(a.gauge[1], pe, 1.0);
}

TEST(PairAllocation, PutsTorqueFirstWhenBothCannotBeMet) {
  const auto robot = test::pneumatic_robot5(dsl::ForceModelKind::TonduLopez);
  const auto& pm = robot.pm;
  const auto q = test::mid_rom(pm);
  const int j = 3;
  const auto m = pair_model(pm, j, q);
  const PairBox box{{50e3, 50e3}, {500e3, 500e3}};
  // A modest torque with a stiffness beyond what both lines at the supply give.
  const double tau = m.torque(300e3, 250e3);
  const double k_max = m.stiffness(500e3, 500e3);
  const auto a = allocate_pair(m, tau, 3 * k_max, box);
  EXPECT_TRUE(a.torque_met);
  EXPECT_NEAR(a.torque, tau, 0.02);
  EXPECT_FALSE(a.stiffness_met);
  EXPECT_GT(a.stiffness, m.stiffness(300e3, 250e3));  // as stiff as the torque allows
  EXPECT_TRUE(a.gauge[0] >= box.lo[0] && a.gauge[0] <= box.hi[0] && a.gauge[1] >= box.lo[1] && a.gauge[1] <= box.hi[1]);
  // A torque beyond the box: the strongest corner, short of the demand.
  const double strongest = std::max(m.torque(500e3, 50e3), m.torque(50e3, 500e3));
  const double sign = m.torque(500e3, 50e3) > m.torque(50e3, 500e3) ? 1 : -1;
  const auto b = allocate_pair(m, sign * 2 * std::abs(strongest), 0.0, box);
  EXPECT_FALSE(b.torque_met);
  EXPECT_NEAR(b.torque, sign > 0 ? m.torque(500e3, 50e3) : m.torque(50e3, 500e3), 1e-9);
}

TEST(PairAllocation, KeepsTheTensioningReflexMinimumAsTheFloor) {
  const auto robot = test::pneumatic_robot5(dsl::ForceModelKind::TonduLopez);
  const auto& pm = robot.pm;
  const auto q = test::mid_rom(pm);
  const auto m = pair_model(pm, 7, q);
  const PairBox box{{120e3, 140e3}, {500e3, 500e3}};
  // A zero-stiffness, zero-torque demand would want both lines empty.
  const auto a = allocate_pair(m, 0.0, 0.0, box);
  EXPECT_GE(a.gauge[0], 120e3 - 1e-6);
  EXPECT_GE(a.gauge[1], 140e3 - 1e-6);
}

}  // namespace
}  // namespace blaberus::control
