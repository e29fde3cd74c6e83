// The pneumatic state: mass conservation, the interlock under any command sequence, switching
// against averaged valves, the shared supply, and joint torques.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "pneumatics/system.h"
#include "pneumatics_test_robot.h"

namespace blaberus::pneumatics {
namespace {

using test::mid_rom;
using test::pneumatic_robot5;

TEST(Chamber, ClosedValvesConserveMassAndFollowThePolytrope) {
  const auto r = pneumatic_robot5();
  const auto& pm = r.pm;
  auto q = mid_rom(pm);
  std::vector<double> p0(pm.lines.size(), 3e5);
  auto s = initial_state(pm, q, p0);
  const auto before = s.lines;
  PneumaticOptions opt;
  // Swing every joint over its range with all valves closed.
  for (int k = 0; k < 2000; ++k) {
    for (std::size_t j = 0; j < q.size(); ++j)
      q[j] = pm.joints[j].rom_min + (pm.joints[j].rom_max - pm.joints[j].rom_min) * 0.5 * (1 + std::sin(0.01 * k + static_cast<double>(j)));
    step(pm, opt, s, q, 5e-4);
  }
  const double n = pm.polytropic_exponent;
  int changed = 0;
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.lines[i].mass, before[i].mass) << pm.lines[i].name;
    // pressure changed only with volume: p V^n is what it was
    EXPECT_NEAR(s.lines[i].pressure * std::pow(s.lines[i].volume, n), before[i].pressure * std::pow(before[i].volume, n),
                1e-9 * before[i].pressure * std::pow(before[i].volume, n));
    changed += std::abs(s.lines[i].pressure - before[i].pressure) > 100.0;
  }
  EXPECT_GT(changed, 10);  // the test moved volumes enough to matter
}

TEST(Chamber, InletFillsAndOutletVents) {
  const auto r = pneumatic_robot5();
  const auto& pm = r.pm;
  const auto q = mid_rom(pm);
  for (const auto model : {dsl::ValveModelKind::Averaged, dsl::ValveModelKind::Switching}) {
    auto s = initial_state(pm, q);
    std::vector<double> d(static_cast<std::size_t>(pm.valve_count()), 0.0);
    d[0] = 1.0;  // RF.gamma flexor inlet
    set_duties(pm, s, d);
    const PneumaticOptions opt{model, 1e-4};
    for (int k = 0; k < 3000; ++k) step(pm, opt, s, q, 1e-4);
    const double filled = line_gauge_pressure(pm, s, 0);
    EXPECT_GT(filled, 0.5 * (pm.supply.regulator_absolute - pm.atmosphere));
    EXPECT_LE(s.lines[0].pressure, pm.supply.regulator_absolute + 1.0);
    EXPECT_NEAR(line_gauge_pressure(pm, s, 1), 0.0, 1e-6);  // the other lines untouched
    d[0] = 0.0;
    d[1] = 1.0;  // its outlet
    set_duties(pm, s, d);
    for (int k = 0; k < 5000; ++k) step(pm, opt, s, q, 1e-4);
    EXPECT_LT(line_gauge_pressure(pm, s, 0), 0.05 * filled);
    EXPECT_GE(s.lines[0].pressure, pm.atmosphere - 1.0);
  }
}

TEST(Interlock, InletAndOutletAreNeverOpenTogether) {
  // Property: random duty commands (many asking for both valves of a line at once), random
  // command times, the switching model at a fine step: never both valves of a line open.
  const auto r = pneumatic_robot5();
  const auto& pm = r.pm;
  const auto q = mid_rom(pm);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    auto s = initial_state(pm, q);
    std::vector<double> d(static_cast<std::size_t>(pm.valve_count()));
    std::uint64_t asked_both = 0;
    const PneumaticOptions opt{dsl::ValveModelKind::Switching, 1e-4};
    for (int k = 0; k < 20000; ++k) {
      if (k % (1 + static_cast<int>(u(rng) * 150)) == 0) {
        for (std::size_t i = 0; i < d.size(); ++i) {
          const double x = u(rng);
          d[i] = x < 0.3 ? 0.0 : x < 0.45 ? 1.0 : u(rng);
        }
        for (std::size_t l = 0; l < pm.lines.size(); ++l) asked_both += d[2 * l] > 0 && d[2 * l + 1] > 0;
        set_duties(pm, s, d);
      }
      step(pm, opt, s, q, 1e-4);
      for (std::size_t l = 0; l < s.lines.size(); ++l)
        ASSERT_FALSE(s.lines[l].valve[0].open && s.lines[l].valve[1].open) << pm.lines[l].name << " at step " << k;
    }
    EXPECT_GT(asked_both, 0u);
    EXPECT_EQ(s.interlock_conflicts, asked_both);  // every such request counted
    EXPECT_EQ(s.interlock_log.size(), std::min<std::size_t>(asked_both, kInterlockLogSize));
    EXPECT_GT(s.interlock_deferrals, 0u);  // and openings waited for the other valve's closing
  }
}

TEST(Interlock, ConflictingRequestTrapsTheAir) {
  const auto r = pneumatic_robot5();
  const auto& pm = r.pm;
  const auto q = mid_rom(pm);
  std::vector<double> p0(pm.lines.size(), 2e5);
  auto s = initial_state(pm, q, p0);
  std::vector<double> d(static_cast<std::size_t>(pm.valve_count()), 0.0);
  d[0] = 1.0;
  d[1] = 0.6;
  set_duties(pm, s, d);
  EXPECT_EQ(s.interlock_conflicts, 1u);
  ASSERT_EQ(s.interlock_log.size(), 1u);
  EXPECT_EQ(s.interlock_log[0].line, 0);
  for (int k = 0; k < 1000; ++k) step(pm, PneumaticOptions{dsl::ValveModelKind::Averaged, 1e-4}, s, q, 1e-4);
  EXPECT_NEAR(line_gauge_pressure(pm, s, 0), 2e5, 1.0);
}

// Mean mass flow of one line's inlet (or outlet) over `periods` PWM periods at `duty`.
double mean_flow(const PneumaticModel& pm, dsl::ValveModelKind model, int valve, double duty, int periods, double p0_gauge) {
  const auto q = test::mid_rom(pm);
  std::vector<double> p0(pm.lines.size(), p0_gauge);
  auto s = initial_state(pm, q, p0);
  std::vector<double> d(static_cast<std::size_t>(pm.valve_count()), 0.0);
  d[static_cast<std::size_t>(valve)] = duty;
  set_duties(pm, s, d);
  const double dt = 2e-5;
  const auto steps = static_cast<int>(std::llround(periods * pm.timing.period / dt));
  const double m0 = s.lines[0].mass;
  for (int k = 0; k < steps; ++k) step(pm, PneumaticOptions{model, dt}, s, q, dt);
  return (s.lines[0].mass - m0) / (steps * dt);
}

TEST(ValveModels, SwitchingAndAveragedAgreeWithin5PercentAt50PercentDuty) {
  // A line with a large tube so that its pressure changes slowly against a PWM period: the
  // averaged model's assumption. Ideal supply so only the valve model differs.
  auto r = pneumatic_robot5(dsl::ForceModelKind::Sarosi, [](dsl::RobotConfig& c) {
    c.pneumatics->joints["front"]["gamma"].flexor.tube_volume = {2e-3};
    c.pneumatics->supply.kind = dsl::SupplyKind::Ideal;
  });
  for (const auto& [valve, p0] : {std::pair{0, 0.0}, std::pair{1, 5e5}}) {
    const double sw = mean_flow(r.pm, dsl::ValveModelKind::Switching, valve, 0.5, 50, p0);
    const double av = mean_flow(r.pm, dsl::ValveModelKind::Averaged, valve, 0.5, 50, p0);
    ASSERT_GT(std::abs(sw), 1e-4) << "the valve barely flowed";
    EXPECT_NEAR(av / sw, 1.0, 0.05) << (valve == 0 ? "inlet" : "outlet") << ": switching " << sw << " kg/s, averaged " << av << " kg/s";
  }
}

TEST(ValveModels, WhereTheyAgreeAndWhereNot) {
  // Over the duty range: with a line whose pressure changes little within a period they agree
  // at every duty; with the bare muscle line filling from empty over 2 periods the pressure
  // rises within each period and the ratio drifts. Both printed for the README.
  auto big = pneumatic_robot5(dsl::ForceModelKind::Sarosi, [](dsl::RobotConfig& c) {
    c.pneumatics->joints["front"]["gamma"].flexor.tube_volume = {2e-3};
    c.pneumatics->supply.kind = dsl::SupplyKind::Ideal;
  });
  auto small = pneumatic_robot5(dsl::ForceModelKind::Sarosi, [](dsl::RobotConfig& c) { c.pneumatics->supply.kind = dsl::SupplyKind::Ideal; });
  for (const double duty : {0.12, 0.2, 0.3, 0.5, 0.7, 0.85}) {
    const double ratio_big = mean_flow(big.pm, dsl::ValveModelKind::Averaged, 0, duty, 50, 0.0) /
                             mean_flow(big.pm, dsl::ValveModelKind::Switching, 0, duty, 50, 0.0);
    const double ratio_small = mean_flow(small.pm, dsl::ValveModelKind::Averaged, 0, duty, 2, 0.0) /
                               mean_flow(small.pm, dsl::ValveModelKind::Switching, 0, duty, 2, 0.0);
    std::cout << "duty " << duty << ": averaged / switching mean inlet flow, 2 L line over 50 periods " << ratio_big
              << ", muscle line filling over 2 periods " << ratio_small << "\n";
    EXPECT_NEAR(ratio_big, 1.0, 0.05) << duty;
  }
}

TEST(ValveModels, EffectiveDutyIncludesTheDelays) {
  const ValveTiming t{0.02, 2e-3, 5e-3};
  EXPECT_EQ(effective_duty(0.0, t), 0.0);
  EXPECT_EQ(effective_duty(0.05, t), 0.0);  // 1 ms command: shorter than the 2 ms opening delay
  EXPECT_NEAR(effective_duty(0.5, t), (10e-3 - 2e-3 + 5e-3) / 0.02, 1e-12);
  EXPECT_EQ(effective_duty(0.9, t), 1.0);  // closes after the next period has begun
  EXPECT_EQ(effective_duty(1.0, t), 1.0);
}

TEST(Supply, ManyValvesOpeningLowerTheSupplyPressure) {
  const auto r = pneumatic_robot5();
  const auto& pm = r.pm;
  const auto q = mid_rom(pm);
  auto drop_with = [&](int inlets) {
    auto s = initial_state(pm, q);
    std::vector<double> d(static_cast<std::size_t>(pm.valve_count()), 0.0);
    for (int l = 0; l < inlets; ++l) d[static_cast<std::size_t>(2 * l)] = 1.0;
    set_duties(pm, s, d);
    double lowest = s.supply_pressure;
    for (int k = 0; k < 400; ++k) {
      step(pm, PneumaticOptions{}, s, q, 5e-4);
      lowest = std::min(lowest, s.supply_pressure);
    }
    return pm.supply.regulator_absolute - lowest;
  };
  const double one = drop_with(1), all = drop_with(pm.line_count());
  EXPECT_LT(one, 0.1 * (pm.supply.regulator_absolute - pm.atmosphere));
  EXPECT_GT(all, 0.3 * (pm.supply.regulator_absolute - pm.atmosphere));
  // An ideal supply does not droop.
  auto ideal = pm;
  ideal.supply.kind = dsl::SupplyKind::Ideal;
  auto s = initial_state(ideal, q);
  std::vector<double> d(static_cast<std::size_t>(pm.valve_count()), 0.0);
  for (int l = 0; l < pm.line_count(); ++l) d[static_cast<std::size_t>(2 * l)] = 1.0;
  set_duties(ideal, s, d);
  for (int k = 0; k < 100; ++k) step(ideal, PneumaticOptions{}, s, q, 5e-4);
  EXPECT_EQ(s.supply_pressure, ideal.supply.regulator_absolute);
}

TEST(Torque, FlexorPressureTurnsTheJointItsWayOnBothSides) {
  const auto r = pneumatic_robot5(dsl::ForceModelKind::Sarosi, test::without_buckling);  // vented lines give nothing
  const auto& pm = r.pm;
  const auto q = mid_rom(pm);
  std::vector<double> tau(pm.joints.size());
  for (const char* name : {"RF.cf", "LF.cf"}) {
    int j = 0;
    while (pm.joints[static_cast<std::size_t>(j)].name != name) ++j;
    std::vector<double> p(pm.lines.size(), 0.0);
    p[static_cast<std::size_t>(2 * j)] = 4e5;  // flexor only
    auto s = initial_state(pm, q, p);
    joint_torques(pm, s, q, tau);
    const double flex = pm.joints[static_cast<std::size_t>(j)].flexion;
    EXPECT_GT(tau[static_cast<std::size_t>(j)] * flex, 1.0) << name;
    for (std::size_t k = 0; k < tau.size(); ++k)
      if (static_cast<int>(k) != j) {
        EXPECT_EQ(tau[k], 0.0);
      }
    // eq. 44 with the reference-angle lever: tau = eff r cos(theta) (F_flexor - F_extensor)
    const auto& line = pm.lines[static_cast<std::size_t>(2 * j)];
    const auto& m = line.muscles[0];
    const double F = muscle_force(pm.types[0], pm.force_model, 4e5, muscle_contraction(m, q.data()));
    const auto& sp = m.spans[0];
    EXPECT_NEAR(std::abs(tau[static_cast<std::size_t>(j)]), sp.efficiency * sp.moment_arm * std::cos(sp.mirror * q[static_cast<std::size_t>(j)] - sp.reference) * F, 1e-9);
  }
  // The left leg's flexion sign is the mirror of the right's.
  EXPECT_EQ(pm.joints[3].flexion, -pm.joints[3 + 12].flexion);
}

TEST(Advance, SubstepsAndTheTorqueAtTheStepsStart) {
  const auto r = pneumatic_robot5();
  const auto& pm = r.pm;
  const auto q = mid_rom(pm);
  std::vector<double> qdot(q.size(), 0.0), tau(q.size());
  auto a = initial_state(pm, q);
  auto b = initial_state(pm, q);
  std::vector<double> d(static_cast<std::size_t>(pm.valve_count()), 0.0);
  d[0] = 1.0;
  set_duties(pm, a, d);
  set_duties(pm, b, d);
  const PneumaticOptions opt{dsl::ValveModelKind::Averaged, 5e-4};
  // The torque handed to the rigid-body step is the one at the step's start (leapfrog with
  // Bullet's symplectic Euler), not the one the filling line reaches at its end.
  std::vector<double> at_start(q.size()), at_end(q.size());
  joint_torques(pm, a, q, at_start);
  advance(pm, opt, a, q, qdot, 0.1, tau);
  joint_torques(pm, a, q, at_end);
  for (std::size_t j = 0; j < q.size(); ++j) EXPECT_NEAR(tau[j], at_start[j], 1e-12 * (1 + std::abs(at_start[j]))) << j;
  EXPECT_GT(std::abs(at_end[0] - at_start[0]), 0.1);  // the inlet filled line 0 meanwhile
  for (int k = 0; k < 200; ++k) step(pm, opt, b, q, 5e-4);
  EXPECT_DOUBLE_EQ(a.lines[0].pressure, b.lines[0].pressure);
  EXPECT_NEAR(a.t, 0.1, 1e-12);
  // A joint moving during the step changes the line volume as it goes.
  auto c = initial_state(pm, q);
  qdot[3] = 1.0;
  advance(pm, opt, c, q, qdot, 0.01, tau);
  std::vector<double> q_end = q;
  q_end[3] += 0.01;
  EXPECT_NEAR(c.lines[6].volume, line_volume(pm, pm.lines[6], q_end.data()), 1e-15);
}

}  // namespace
}  // namespace blaberus::pneumatics
