// The pressure loop per line (control/pressure_loop.h) on one of Robot V's chambers held still:
// a 100 kPa step rises 10-90 % no slower than 1.5 times the same chamber's rise with its inlet
// fully open (the valve-limited rise), overshoots by at most 10 %, and the same down with the
// outlet; inlet and outlet never open together; the feed-forward inverts the valve model.
#include <gtest/gtest.h>

#include <cmath>

#include "control/pressure_loop.h"
#include "pneumatics/system.h"
#include "pneumatics/valve.h"
#include "pneumatics_test_robot.h"

namespace blaberus::control {
namespace {

struct StepTrace {
  double t10 = NAN, t90 = NAN, peak = 0;  // peak: the furthest past the start, as a fraction of the step
  bool both_open = false;
};

// One chamber (RF.cf's flexor line at mid range) from p0 [Pa gauge] to p1. `policy` gives the
// inlet and outlet duties each 1 ms control tick; 0.1 ms substeps; averaged or switching valves.
template <class Policy>
StepTrace run_chamber(const pneumatics::PneumaticModel& pm, double p0, double p1, bool switching, Policy policy) {
  const auto q = test::mid_rom(pm);
  const auto& line = pm.lines[0];
  const double v = pneumatics::line_volume(pm, line, q.data());
  pneumatics::Chamber c;
  c.v = v;
  c.p = pm.atmosphere + p0;
  c.m = c.p * v / (pneumatics::kGasConstantAir * pm.temperature);
  const pneumatics::ChamberGas gas{pm.flow, pm.temperature, pm.atmosphere, pm.polytropic_exponent};
  StepTrace r;
  std::array<double, 2> duty{0, 0};
  pneumatics::ValveState valve[2];
  const double sub = 1e-4, span = p1 - p0;
  double last = c.p;
  for (int k = 0; k < 4000; ++k) {
    const double t = k * sub;
    if (k % 10 == 0) {
      duty = policy(c.p, v, (c.p - last) / 1e-3);
      last = c.p;
    }
    if (duty[0] > 0 && duty[1] > 0) r.both_open = true;
    std::array<double, 2> open{};
    for (int i = 0; i < 2; ++i) {
      if (switching) {
        pneumatics::update_valve(valve[i], pneumatics::pwm_command(duty[i], pm.timing.period, t), t, pm.timing);
        open[i] = valve[i].open ? 1.0 : 0.0;
      } else {
        open[i] = pneumatics::effective_duty(duty[i], pm.timing);
      }
    }
    pneumatics::step_chamber(c, v, open, pm.supply.regulator_absolute, gas, sub);
    const double frac = (c.p - pm.atmosphere - p0) / span;
    if (std::isnan(r.t10) && frac >= 0.1) r.t10 = t;
    if (std::isnan(r.t90) && frac >= 0.9) r.t90 = t;
    r.peak = std::max(r.peak, frac);
  }
  return r;
}

struct Case {
  bool up;
  bool switching;
};

class PressureStep : public ::testing::TestWithParam<Case> {};

TEST_P(PressureStep, RisesWithinOneAndAHalfTimesTheValveLimitedRiseWithoutOvershoot) {
  const auto robot = test::pneumatic_robot5();
  const auto& pm = robot.pm;
  const bool up = GetParam().up, switching = GetParam().switching;
  const double p0 = up ? 150e3 : 250e3, p1 = up ? 250e3 : 150e3;
  // The valve-limited rise: the one valve that moves the pressure the right way fully open.
  const auto full = run_chamber(pm, p0, p1, switching, [&](double, double, double) { return up ? std::array<double, 2>{1, 0} : std::array<double, 2>{0, 1}; });
  PressureLoopSettings ls;
  ls.minimum_pulse = switching;
  PressureLoop loop(pm, ls);
  const auto closed = run_chamber(pm, p0, p1, switching, [&](double p, double v, double rate) { return loop.duties(pm.atmosphere + p1, 0.0, {p, v, 0.0, rate}); });
  ASSERT_TRUE(std::isfinite(full.t90)) << "the full valve never reached the demand";
  ASSERT_TRUE(std::isfinite(closed.t90)) << "the loop never reached 90 % of the step";
  const double rise_full = full.t90 - full.t10, rise = closed.t90 - closed.t10;
  EXPECT_LE(rise, 1.5 * rise_full) << "loop " << rise * 1e3 << " ms, full valve " << rise_full * 1e3 << " ms";
  EXPECT_LE(closed.peak, 1.10) << "overshoot " << 100 * (closed.peak - 1) << " %";
  EXPECT_FALSE(closed.both_open);
}

INSTANTIATE_TEST_SUITE_P(UpAndDown, PressureStep,
                         ::testing::Values(Case{true, false}, Case{false, false}, Case{true, true}, Case{false, true}),
                         [](const auto& info) { return std::string(info.param.up ? "Up" : "Down") + (info.param.switching ? "Switching" : "Averaged"); });

TEST(PressureLoop, HoldsBothValvesClosedInsideTheDeadbandAndPicksTheValveByTheErrorsSign) {
  const auto robot = test::pneumatic_robot5();
  const auto& pm = robot.pm;
  PressureLoop loop(pm, PressureLoopSettings{});
  const double p = pm.atmosphere + 200e3, v = 1e-4;
  EXPECT_EQ(loop.duties(p + 1e3, 0, {p, v, 0}), (std::array<double, 2>{0, 0}));
  const auto in = loop.duties(p + 30e3, 0, {p, v, 0});
  EXPECT_GT(in[0], 0);
  EXPECT_EQ(in[1], 0);
  const auto out = loop.duties(p - 30e3, 0, {p, v, 0});
  EXPECT_EQ(out[0], 0);
  EXPECT_GT(out[1], 0);
  // A chamber growing at the demand needs air to hold it: the feed-forward opens the inlet more.
  const auto growing = loop.duties(p + 5e3, 0, {p, v, 2e-4});
  const auto still = loop.duties(p + 5e3, 0, {p, v, 0});
  EXPECT_GT(growing[0], still[0]);
  // No reading (NaN) or a NaN demand: closed.
  EXPECT_EQ(loop.duties(NAN, 0, {p, v, 0}), (std::array<double, 2>{0, 0}));
}

TEST(PressureLoop, FeedForwardIsTheValveModelsInverse) {
  const auto robot = test::pneumatic_robot5();
  const auto& pm = robot.pm;
  PressureLoopSettings s;
  s.feedback = 0;
  PressureLoop loop(pm, s);
  // The open fraction asked for a rate, times the full inlet's pressure rate, gives that rate back.
  const double p = pm.atmosphere + 100e3, v = 1.5e-4, rate = 4e5;
  const double open = loop.feed_forward(p + rate * s.time_constant, 0, {p, v, 0});
  const double mdot_full = pneumatics::mass_flow(pm.flow, pm.supply.regulator_absolute, pm.temperature, p, pm.temperature);
  const double dpdt = open * mdot_full * pm.polytropic_exponent * pneumatics::kGasConstantAir * pm.temperature / v;
  EXPECT_NEAR(dpdt, rate, 1e-6 * rate);
  // And the PWM inverse of that fraction opens the valve for that fraction of its period.
  for (double e : {0.3, 0.5, 0.9}) EXPECT_NEAR(pneumatics::effective_duty(pneumatics::duty_for_effective(e, pm.timing), pm.timing), e, 1e-9);
}

}  // namespace
}  // namespace blaberus::control
