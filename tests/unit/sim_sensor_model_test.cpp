// The sensor model: ADC quantisation and clamping over the calibrated span, seeded Gaussian
// noise, and the first-order lag of each reading.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/errors.h"
#include "dsl/tree.h"
#include "sim/sensor_model.h"
#include "seam_test_layouts.h"

namespace blaberus::sim {
namespace {

using seam::Sensors;
namespace testing = seam::testing;

constexpr double kDeg = std::numbers::pi / 180;

dsl::SensorModelConfig enabled(int bits = 8) {
  dsl::SensorModelConfig c;
  c.enabled = true;
  c.bits = bits;
  return c;
}

// Three joints: ROMs of -1..1, 0..2 and -0.5..0.3 rad.
const std::vector<std::pair<double, double>> kRanges{{-1, 1}, {0, 2}, {-0.5, 0.3}};
constexpr double kFullScale = 1e6;  // [Pa]

Sensors readings(double angle, std::optional<double> pressure = std::nullopt) {
  Sensors s(testing::three_joint_layout());
  for (auto& j : s.joints()) {
    j.angle = angle;
    j.flexor_pressure = pressure;
    j.extensor_pressure = pressure;
  }
  return s;
}

TEST(SensorModel, DisabledLeavesReadingsExact) {
  SensorModel m(dsl::SensorModelConfig{}, kRanges, kFullScale, 1);
  Sensors s = readings(0.123456789, 2.5e5);
  s.joint(1).velocity = 0.7;
  s.joint(2).extensor_pressure.reset();
  m.apply(s, 0.001);
  EXPECT_EQ(s.joint(0).angle, 0.123456789);
  EXPECT_EQ(s.joint(0).flexor_pressure, 2.5e5);
  EXPECT_EQ(s.joint(1).velocity, 0.7);
  EXPECT_FALSE(s.joint(2).extensor_pressure.has_value());
}

TEST(SensorModel, QuantisesToOneCountInHalfACount) {
  auto c = enabled(8);
  c.calibration_margin = {0};
  SensorModel m(c, kRanges, kFullScale, 1);
  const double step = 2.0 / 255;
  EXPECT_DOUBLE_EQ(m.angle_resolution(0), step);
  EXPECT_DOUBLE_EQ(m.angle_resolution(2), 0.8 / 255);
  EXPECT_DOUBLE_EQ(m.pressure_resolution(), kFullScale / 255);
  double worst = 0;
  for (double a = -1; a <= 1; a += 0.000731) {
    Sensors s = readings(a, a * 4e5 + 5e5);
    m.apply(s, 0.001);
    const double err = std::abs(*s.joint(0).angle - a);
    worst = std::max(worst, err);
    EXPECT_LE(err, step / 2 + 1e-12) << a;
    const double counts = (*s.joint(0).angle + 1) / step;
    EXPECT_NEAR(counts, std::round(counts), 1e-9) << "not on a count: " << a;
    EXPECT_LE(std::abs(*s.joint(0).flexor_pressure - (a * 4e5 + 5e5)), kFullScale / 255 / 2 + 1e-6);
  }
  EXPECT_GT(worst, 0.45 * step);  // the rounding is really there
}

TEST(SensorModel, ClampsToTheCalibratedSpan) {
  auto c = enabled(10);
  c.calibration_margin = dsl::degrees(5);
  SensorModel m(c, kRanges, kFullScale, 1);
  const auto [lo, hi] = m.calibrated_range(1);
  EXPECT_DOUBLE_EQ(lo, -5 * kDeg);
  EXPECT_DOUBLE_EQ(hi, 2 + 5 * kDeg);
  EXPECT_DOUBLE_EQ(m.angle_resolution(1), (2 + 10 * kDeg) / 1023);
  Sensors s = readings(0);
  s.joint(1).angle = 2 + 3 * kDeg;  // beyond the ROM, inside the margin: still read
  s.joint(0).angle = 1.5;           // beyond the span: the top count
  s.joint(2).angle = -2.0;          // below: the bottom count
  s.joint(0).flexor_pressure = -10.0;
  s.joint(0).extensor_pressure = 3 * kFullScale;
  m.apply(s, 0.001);
  EXPECT_NEAR(*s.joint(1).angle, 2 + 3 * kDeg, m.angle_resolution(1) / 2);
  EXPECT_DOUBLE_EQ(*s.joint(0).angle, 1 + 5 * kDeg);
  EXPECT_DOUBLE_EQ(*s.joint(2).angle, -0.5 - 5 * kDeg);
  EXPECT_EQ(*s.joint(0).flexor_pressure, 0.0);
  EXPECT_DOUBLE_EQ(*s.joint(0).extensor_pressure, kFullScale);
}

std::vector<double> noisy_sequence(SensorModel& m, int n) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    Sensors s = readings(0.1, 4e5);
    m.apply(s, 0.001);
    out.push_back(*s.joint(0).angle);
    out.push_back(*s.joint(2).extensor_pressure);
  }
  return out;
}

TEST(SensorModel, NoiseIsDeterministicFromTheSeed) {
  auto c = enabled(16);
  c.angle_noise = dsl::degrees(0.5);
  c.pressure_noise = {2000};
  SensorModel a(c, kRanges, kFullScale, 42), b(c, kRanges, kFullScale, 42), other(c, kRanges, kFullScale, 43);
  const auto sa = noisy_sequence(a, 200);
  EXPECT_EQ(sa, noisy_sequence(b, 200));
  EXPECT_NE(sa, noisy_sequence(other, 200));
  a.reset();
  EXPECT_EQ(sa, noisy_sequence(a, 200));  // reset replays the same noise
}

TEST(SensorModel, NoiseHasTheConfiguredSpread) {
  auto c = enabled(24);  // counts far finer than the noise
  c.angle_noise = dsl::degrees(1);
  c.pressure_noise = {5000};
  SensorModel m(c, kRanges, kFullScale, 7);
  const int n = 20000;
  double sa = 0, saa = 0, sp = 0, spp = 0;
  for (int i = 0; i < n; ++i) {
    Sensors s = readings(0.2, 5e5);
    m.apply(s, 0.001);
    const double da = *s.joint(0).angle - 0.2, dp = *s.joint(1).flexor_pressure - 5e5;
    sa += da;
    saa += da * da;
    sp += dp;
    spp += dp * dp;
  }
  const double sd_a = std::sqrt(saa / n - (sa / n) * (sa / n)), sd_p = std::sqrt(spp / n - (sp / n) * (sp / n));
  EXPECT_NEAR(sd_a, 1 * kDeg, 0.1 * kDeg);
  EXPECT_NEAR(sd_p, 5000, 500);
  EXPECT_NEAR(sa / n, 0.0, 4 * kDeg / std::sqrt(n));  // unbiased
  EXPECT_NEAR(sp / n, 0.0, 4 * 5000 / std::sqrt(n));
}

TEST(SensorModel, LagReaches63PercentAfterOneTimeConstant) {
  auto c = enabled(24);
  c.lag = dsl::seconds(0.1);
  for (double dt : {0.001, 0.01, 0.05}) {
    SensorModel m(c, kRanges, kFullScale, 1);
    Sensors s = readings(0.0, 1e5);
    m.apply(s, dt);  // the first reading primes the filter
    EXPECT_NEAR(*s.joint(0).angle, 0.0, 1e-6);
    double t = 0;
    while (t < 0.1 - 1e-9) {
      s = readings(0.5, 3e5);
      m.apply(s, dt);
      t += dt;
    }
    const double tol = 2 * m.angle_resolution(0);
    EXPECT_NEAR(*s.joint(0).angle, 0.5 * (1 - std::exp(-1.0)), tol) << "dt " << dt;
    EXPECT_NEAR(*s.joint(0).flexor_pressure, 1e5 + 2e5 * (1 - std::exp(-1.0)), 2 * m.pressure_resolution()) << "dt " << dt;
  }
}

TEST(SensorModel, AbsentReadingsStayAbsent) {
  SensorModel m(enabled(8), kRanges, kFullScale, 1);
  Sensors s(testing::three_joint_layout());
  s.joint(1).angle = 0.5;
  m.apply(s, 0.001);
  EXPECT_FALSE(s.joint(0).angle.has_value());
  EXPECT_FALSE(s.joint(1).flexor_pressure.has_value());
  EXPECT_TRUE(s.joint(1).angle.has_value());
  EXPECT_FALSE(s.foot(0).force.has_value());
}

TEST(SensorModel, MisuseIsRefused) {
  SensorModel m(enabled(8), kRanges, kFullScale, 1);
  Sensors wrong(testing::robot_v_layout());
  EXPECT_THROW(m.apply(wrong, 0.001), RunError);
  Sensors s = readings(0);
  EXPECT_THROW(m.apply(s, -0.001), RunError);
  EXPECT_THROW(m.apply(s, std::nan("")), RunError);
  EXPECT_THROW(SensorModel(enabled(8), std::vector<std::pair<double, double>>{{1, 1}}, kFullScale, 1), InputError);
  EXPECT_THROW(SensorModel(enabled(8), std::vector<model::AdcMap>{{10, 0}}, kFullScale, 1), InputError);  // no gain
  EXPECT_THROW(SensorModel(enabled(8), kRanges, 0, 1), InputError);
  EXPECT_THROW(SensorModel(enabled(40), kRanges, kFullScale, 1), InputError);
}

TEST(SensorModelConfig, ParsesAndChecksItsLimits) {
  const dsl::Node n = dsl::parse_yaml("enabled: true\nbits: 12\nangle_noise: 0.2 deg\npressure_noise: 1 kPa\nlag: 5 ms\n", "s.yaml");
  dsl::ParseContext ctx;
  dsl::SensorModelConfig c;
  dsl::read_value(n, c, "dynamics.sensors", ctx, {});
  ASSERT_TRUE(ctx.diags.empty()) << ctx.diags.front().str();
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.bits, 12);
  EXPECT_NEAR(c.angle_noise.si, 0.2 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(c.pressure_noise.si, 1000);
  EXPECT_DOUBLE_EQ(c.lag.si, 0.005);
  EXPECT_NEAR(c.calibration_margin.si, 5 * kDeg, 1e-15);  // untouched default
  const dsl::Node bad = dsl::parse_yaml("bits: 30\nlag: 5 deg\n", "s.yaml");
  dsl::ParseContext bctx;
  dsl::read_value(bad, c, "dynamics.sensors", bctx, {});
  ASSERT_EQ(bctx.diags.size(), 2u);
  EXPECT_NE(bctx.diags[0].message.find("above the maximum 24"), std::string::npos) << bctx.diags[0].message;
  EXPECT_EQ(bctx.diags[1].key_path, "dynamics.sensors.lag");
}

}  // namespace
}  // namespace blaberus::sim
