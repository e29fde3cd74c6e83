// Step and sinusoidal responses of sampled signals (analysis/tracking_response.h) on signals
// whose answers are known: a first-order lag's rise, a known overshoot, a sine's amplitude and
// phase, and the -3 dB frequency of a first-order low pass.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/tracking_response.h"

namespace blaberus::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> times(double dt, double end) {
  std::vector<double> t;
  for (int i = 0; i * dt <= end + 1e-12; ++i) t.push_back(i * dt);
  return t;
}

TEST(TrackingResponse, AFirstOrderLagRisesInTauLnNineBothWays) {
  const double tau = 0.01, t_step = 0.05;
  const auto t = times(1e-4, 0.3);
  for (const bool up : {true, false}) {
    const double from = up ? 150 : 250, to = up ? 250 : 150;
    std::vector<double> y;
    for (double ti : t) y.push_back(ti < t_step ? from : to + (from - to) * std::exp(-(ti - t_step) / tau));
    const auto r = step_response(t, y, t_step, from, to);
    EXPECT_TRUE(r.reached);
    EXPECT_NEAR(r.rise, tau * std::log(9.0), 1e-5);
    EXPECT_NEAR(r.delay, -tau * std::log(0.9), 1e-5);
    EXPECT_EQ(r.overshoot, 0.0);
    EXPECT_NEAR(r.final_error, 0.0, 1e-6);
  }
}

TEST(TrackingResponse, OvershootAndFinalErrorAreMeasuredPastTheNewLevel) {
  const auto t = times(1e-3, 1.0);
  std::vector<double> y;
  // Down from 10 to 0: dips to -1.5 (15 % of the step), settles at 0.4 short of the demand.
  for (double ti : t) y.push_back(ti < 0.1 ? 10.0 : (ti < 0.3 ? -1.5 : 0.4));
  const auto r = step_response(t, y, 0.1, 10, 0);
  EXPECT_NEAR(r.overshoot, 15.0, 1e-9);
  EXPECT_NEAR(r.final_error, -0.4, 1e-9);
  // Never reaching 90 %: not reached, rise NaN.
  std::vector<double> slow(t.size(), 10.0);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 0.1) slow[i] = 5.0;
  const auto s = step_response(t, slow, 0.1, 10, 0);
  EXPECT_FALSE(s.reached);
  EXPECT_TRUE(std::isnan(s.rise));
  EXPECT_THROW(step_response(t, slow, 0.1, 3, 3), std::invalid_argument);
}

TEST(TrackingResponse, TheSineFitReturnsAmplitudePhaseAndOffsetAndTheLagBetweenTwoSines) {
  const double f = 5.0;
  const auto t = times(1e-3, 1.0);
  std::vector<double> d, y;
  for (double ti : t) {
    d.push_back(200 + 25 * std::sin(2 * kPi * f * ti));
    y.push_back(198 + 20 * std::sin(2 * kPi * f * ti - 0.6) + 3 * std::sin(2 * kPi * 3 * f * ti));  // a harmonic the fit ignores
  }
  const auto fit = fit_sine(t, y, f, 0.2, 0.8);
  EXPECT_NEAR(fit.offset, 198, 1e-9);
  EXPECT_NEAR(fit.amplitude, 20, 1e-9);
  EXPECT_NEAR(fit.phase, -0.6, 1e-9);
  const auto p = frequency_point(t, d, y, f, 0.2, 0.8);
  EXPECT_NEAR(p.ratio, 0.8, 1e-9);
  EXPECT_NEAR(p.phase_lag, 0.6, 1e-9);
  EXPECT_THROW(fit_sine(t, y, f, 0.5, 0.5005), std::invalid_argument);
}

TEST(TrackingResponse, MinusThreeDecibelsOfAFirstOrderLowPassIsItsCorner) {
  const double fc = 7.0;
  std::vector<FrequencyPoint> pts;
  for (double f : {1.0, 2.0, 5.0, 6.9, 7.1, 10.0, 20.0}) pts.push_back({f, 1.0 / std::hypot(1.0, f / fc), std::atan(f / fc)});
  const auto b = minus_3db(pts);
  ASSERT_EQ(b.where, Bandwidth::Where::Found);
  // Exactly -3 dB (not the corner's -3.01) where 1 + (f / fc)^2 = 10^0.3.
  EXPECT_NEAR(b.frequency, fc * std::sqrt(std::pow(10.0, 0.3) - 1.0), 1e-3);
  // Never down 3 dB, or already down at the first point.
  EXPECT_EQ(minus_3db({{1, 0.99, 0}, {20, 0.8, 0}}).where, Bandwidth::Where::AboveHighest);
  EXPECT_EQ(minus_3db({{1, 0.5, 0}, {20, 0.1, 0}}).where, Bandwidth::Where::BelowLowest);
  EXPECT_EQ(minus_3db({}).where, Bandwidth::Where::None);
  EXPECT_NEAR(decibels(std::sqrt(0.5)), -3.0103, 1e-4);
}

}  // namespace
}  // namespace blaberus::analysis
