#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/errors.h"
#include "seam/clock.h"

using namespace blaberus::seam;

namespace {
std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const blaberus::InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}
}  // namespace

TEST(SeamClock, RatesAreWholeNumbersOfBaseTicks) {
  const Clock c = Clock::from_hz(10000);
  EXPECT_EQ(c.rate_from_hz("control rate", 1000).period(), 10);
  EXPECT_EQ(c.rate_from_period("PWM period", 0.020).period(), 200);
  EXPECT_EQ(c.rate_from_period("window", 0.060).period(), 600);
  EXPECT_EQ(c.rate_from_period("control period", 0.7e-3).period(), 7);  // 7.000000000000001 in binary
  EXPECT_EQ(c.ticks("duration", 1.2), 12000);
  EXPECT_DOUBLE_EQ(c.seconds(12000), 1.2);
}

TEST(SeamClock, PeriodThatDoesNotDivideIsRefusedNamingTheQuantity) {
  const Clock c = Clock::from_hz(10000);
  EXPECT_EQ(input_error_of([&] { (void)c.rate_from_period("control period", 0.75e-3); }),
            "control period 0.75 ms is not a multiple of the 0.1 ms base tick");
  const Clock k = Clock::from_hz(1000);
  EXPECT_EQ(input_error_of([&] { (void)k.rate_from_period("control period", 0.7e-3); }),
            "control period 0.7 ms is not a multiple of the 1 ms base tick");
  EXPECT_EQ(input_error_of([&] { (void)c.rate_from_hz("control rate", 3000); }),
            "control rate 3000 Hz (period 0.333333 ms) is not a multiple of the 0.1 ms base tick");
  EXPECT_EQ(input_error_of([&] { (void)c.ticks("duration", 1.00005); }),
            "duration 1.00005 s is not a multiple of the 0.1 ms base tick");
}

TEST(SeamClock, ShorterThanATickAndNonsenseAreRefused) {
  const Clock c = Clock::from_hz(10000);
  EXPECT_THROW((void)c.rate_from_period("physics substep", 0.05e-3), blaberus::InputError);
  EXPECT_THROW((void)c.rate_from_period("physics substep", 0.0), blaberus::InputError);
  EXPECT_THROW((void)c.rate_from_hz("PWM rate", std::nan("")), blaberus::InputError);
  EXPECT_THROW((void)Clock::from_hz(-1), blaberus::InputError);
  EXPECT_THROW((void)c.rate_from_ticks("control period", 0), blaberus::InputError);
}

TEST(SeamClock, BaseFromPeriodIsExactForIntegerFrequencies) {
  const Clock c = Clock::from_period(0.1e-3);
  EXPECT_EQ(c.base_hz(), 10000.0);
  EXPECT_DOUBLE_EQ(c.seconds(7), 0.7e-3);
}

TEST(SeamClock, RateMustBeMultipleOfFinerRate) {
  const Clock c = Clock::from_hz(10000);
  const Rate physics = c.rate_from_period("physics substep", 1e-3);
  const Rate control = c.rate_from_period("control period", 1.5e-3);
  EXPECT_EQ(input_error_of([&] { control.require_multiple_of(physics); }),
            "control period 1.5 ms is not a multiple of the physics substep 1 ms");
  EXPECT_EQ(c.rate_from_period("PWM period", 20e-3).multiple_of(physics), 20);
}

// Base 10 kHz, control 1 kHz, PWM 50 Hz, 60 ms windows over 1.2 s: exactly 1200 / 60 / 20
// events, and every window edge is also a PWM edge and a control tick.
TEST(SeamClock, RatesLineUpExactlyOver1200ms) {
  const Clock c = Clock::from_hz(10000);
  const Rate control = c.rate_from_hz("control rate", 1000);
  const Rate pwm = c.rate_from_hz("PWM rate", 50);
  const Rate window = c.rate_from_period("window", 0.060);
  const Ticks duration = c.ticks("duration", 1.2);
  int n_control = 0, n_pwm = 0, n_window = 0;
  for (Ticks t = 0; t < duration; ++t) {
    n_control += control.fires_at(t);
    n_pwm += pwm.fires_at(t);
    if (window.fires_at(t)) {
      ++n_window;
      EXPECT_TRUE(pwm.fires_at(t) && control.fires_at(t)) << "window edge at tick " << t;
    }
  }
  EXPECT_EQ(n_control, 1200);
  EXPECT_EQ(n_pwm, 60);
  EXPECT_EQ(n_window, 20);
  EXPECT_EQ(control.count_in(0, duration), 1200);
  EXPECT_EQ(pwm.count_in(0, duration), 60);
  EXPECT_EQ(window.count_in(0, duration), 20);
  EXPECT_EQ(window.multiple_of(pwm), 3);
  EXPECT_EQ(pwm.multiple_of(control), 20);
}

TEST(SeamClock, CountInHandlesPartialSpans) {
  const Rate r = Clock::from_hz(10000).rate_from_ticks("window", 600);
  EXPECT_EQ(r.count_in(1, 600), 0);
  EXPECT_EQ(r.count_in(1, 601), 1);
  EXPECT_EQ(r.count_in(600, 600), 0);
  EXPECT_EQ(r.next_at_or_after(601), 1200);
}

TEST(SeamClock, DurationsAreFormattedInHumanUnits) {
  EXPECT_EQ(format_duration(0.7e-3), "0.7 ms");
  EXPECT_EQ(format_duration(1.2), "1.2 s");
  EXPECT_EQ(format_duration(5e-6), "5 us");
}
