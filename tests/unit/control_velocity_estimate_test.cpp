// PD's joint rate comes from the angle readings, as on Robot V (no velocity sensors): the
// estimator's lag and error on a sinusoid, exact and through the 8-bit A/D of table 11, and the
// controller's commands, which a plant's velocity reading (however wrong) does not change.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>

#include "control/joint_control.h"
#include "control/velocity_estimator.h"
#include "control/walking_controller.h"
#include "model/joint_calibration.h"
#include "pneumatics_test_robot.h"
#include "seam_test_layouts.h"
#include "seam/mock_plant.h"
#include "sim/bullet_plant.h"
#include "sim/sensor_model.h"

namespace blaberus {
namespace {

using control::VelocityEstimator;
using seam::CommandInterface;

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 1e-3;                            // the walking control period
constexpr double kAmp = 0.3, kFreq = 1.0;               // [rad], [Hz]: a gait-like joint swing
constexpr double kPeak = kAmp * 2 * kPi * kFreq;        // [rad/s]
constexpr double kCutoff = 25;                          // [Hz], joint_control.velocity_filter's default
constexpr double kLag = 1 / (2 * kPi * kCutoff) + kDt / 2;  // [s] the low pass's and the difference's

double angle(double t) { return kAmp * std::sin(2 * kPi * kFreq * t); }
double rate(double t) { return kAmp * 2 * kPi * kFreq * std::cos(2 * kPi * kFreq * t); }

struct Errors {
  double raw = 0;      // max |estimate - true rate now|
  double delayed = 0;  // max |estimate - true rate kLag ago|
  double rms_delayed = 0;
};

// Runs the estimator over 2 s of readings (`read` turns the true angle into a reading) and
// measures it after the first 0.3 s (the filter's start).
Errors track(VelocityEstimator& e, const std::function<double(double)>& read) {
  Errors out;
  double sum = 0;
  int n = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * kDt;
    const double v = e.update(0, read(angle(t)), t);
    if (t < 0.3) continue;
    out.raw = std::max(out.raw, std::abs(v - rate(t)));
    const double d = v - rate(t - kLag);
    out.delayed = std::max(out.delayed, std::abs(d));
    sum += d * d;
    ++n;
  }
  out.rms_delayed = std::sqrt(sum / n);
  return out;
}

// (c) Exact angles: the estimate is the true rate delayed by 1/(2 pi fc) + dt/2 (6.9 ms at
// 25 Hz), within 0.5 % of the peak rate; undelayed the lag costs under 5 % of the peak.
TEST(VelocityEstimator, TracksASinusoidWithItsStatedLag) {
  VelocityEstimator e(1, kCutoff);
  const Errors err = track(e, [](double q) { return q; });
  EXPECT_LT(err.delayed, 0.005 * kPeak) << "lag-corrected error";
  EXPECT_LT(err.raw, 0.05 * kPeak) << "error with the lag";
  EXPECT_GT(err.raw, 0.02 * kPeak) << "the lag really is there (about 4.3 % of the peak)";
  // A slower filter lags more: the stated lag is the filter's, not luck.
  VelocityEstimator slow(1, 5);
  EXPECT_GT(track(slow, [](double q) { return q; }).delayed, 0.02 * kPeak);
}

// (c) Through Robot V's 8-bit A/D (RF.cf, row 22: 0.58 deg per count, the coarsest front-leg
// joint but FT): the count steps add noise, which the low pass keeps to about a quarter of the peak (rms);
// the plain backward difference would not.
TEST(VelocityEstimator, TracksASinusoidReadThroughTheEightBitAdc) {
  const model::AdcMap rf_cf{156.2399, -1.7331 * 180 / kPi};  // count = b + m * degrees (engine angles)
  dsl::SensorModelConfig cfg;
  cfg.enabled = true;
  sim::SensorModel adc(cfg, std::vector<model::AdcMap>(3, rf_cf), 1e6, 1);
  seam::Sensors s(seam::testing::three_joint_layout());
  const auto read = [&](double q) {
    s.joint(0).angle = q + 5 * kPi / 180;  // RF.cf walks around 5 deg
    adc.apply(s, kDt);
    return *s.joint(0).angle;
  };
  VelocityEstimator e(1, kCutoff);
  const Errors err = track(e, read);
  // Measured: rms 23 %, worst 60 % of the peak rate (a count step is 10 rad/s for one tick).
  EXPECT_LT(err.rms_delayed, 0.3 * kPeak);
  EXPECT_LT(err.delayed, 0.75 * kPeak);
  VelocityEstimator plain(1, std::numeric_limits<double>::infinity());
  adc.reset();
  const Errors raw = track(plain, read);
  EXPECT_GT(raw.delayed, 3 * kPeak) << "one count in one tick is a spike of 10 rad/s";
  EXPECT_GT(raw.rms_delayed, 2 * err.rms_delayed);
}

TEST(VelocityEstimator, StartsAtRestAndSpansAGap) {
  VelocityEstimator e(2, kCutoff);
  EXPECT_EQ(e.update(0, 0.4, 0.0), 0.0);  // the first reading: no difference yet
  // 10 ms later (a dropout in between) at 1 rad/s: one filter step of 10 ms.
  EXPECT_NEAR(e.update(0, 0.41, 0.01), 1.0 * -std::expm1(-2 * kPi * kCutoff * 0.01), 1e-12);
  EXPECT_EQ(e.estimate(1), 0.0);
  const double v = e.estimate(0);
  EXPECT_EQ(e.update(0, 5.0, 0.01), v) << "no time passed: nothing to difference";
  e.reset();
  EXPECT_EQ(e.update(0, 0.5, 0.02), 0.0);
  EXPECT_THROW(VelocityEstimator(1, 0), InputError);
}

// The D term of the walking controller on a valve plant, driven through `readings_of(t)`.
std::vector<std::array<double, 4>> pd_commands(const test::PneumaticRobot& r, const std::function<void(seam::MockPlant&, double)>& set) {
  seam::MockPlant plant(seam::layout_of(r.model), seam::Clock::from_hz(1000), {.name = "valves", .accepts = CommandInterface::ValveDuty});
  control::WalkingControllerSetup setup;
  setup.model = &r.model;
  setup.control_dt = kDt;
  setup.pneumatics = &r.pm;
  dsl::JointControlConfig cfg;
  cfg.kind = dsl::JointControlKind::PD;
  cfg.gains.kp.si = 0.0;  // the D term alone
  cfg.gains.kd.si = 0.3;
  cfg.deadband = 0.0;
  setup.joint_control = control::make_controller(cfg, false, r.pm);
  setup.hold_pose = true;
  setup.hold_q = test::mid_rom(r.pm);
  control::WalkingController ctl(std::move(setup), plant.interfaces());
  seam::Sensors sensors(plant.layout());
  seam::Commands cmd(plant.layout());
  std::vector<std::array<double, 4>> out;
  for (int k = 0; k < 400; ++k) {
    set(plant, k * kDt);
    plant.read(sensors);
    ctl(sensors, cmd);
    plant.write(cmd);
    plant.advance(1);
    for (int j = 0; j < r.model.joint_count(); ++j) out.push_back(cmd.joint(j).duty);
  }
  return out;
}

// (b) The controller's D term uses the estimate: a plant whose velocity reading is wildly wrong
// (or exact) gets the same commands, and those commands are the braking the estimate asks for.
TEST(WalkingController, ThePdRateIsEstimatedFromAnglesAndNoVelocityReadingChangesTheCommands) {
  const auto r = test::pneumatic_robot5();
  const auto q0 = test::mid_rom(r.pm);
  const auto swing = [&](seam::MockPlant& p, double t, std::optional<double> (*velocity)(double)) {
    for (int j = 0; j < r.pm.joint_count(); ++j) {
      auto& js = p.readings().joint(j);
      js.angle = q0[static_cast<std::size_t>(j)] + angle(t);
      js.velocity = velocity(t);
    }
  };
  const auto truth = pd_commands(r, [&](seam::MockPlant& p, double t) { swing(p, t, [](double tt) -> std::optional<double> { return rate(tt); }); });
  const auto wild = pd_commands(r, [&](seam::MockPlant& p, double t) { swing(p, t, [](double) -> std::optional<double> { return -1e3; }); });
  const auto none = pd_commands(r, [&](seam::MockPlant& p, double t) { swing(p, t, [](double) -> std::optional<double> { return std::nullopt; }); });
  ASSERT_EQ(truth.size(), wild.size());
  EXPECT_EQ(truth, wild) << "a velocity reading of -1000 rad/s changed the commands: the D term reads the plant's velocity";
  EXPECT_EQ(truth, none);
  // And the D term is really acting, with the estimate: at t = 0.3 s (k = 300) the joints turn at
  // rate(0.3 s - lag) by the estimate, and -kd * estimate sets the duty.
  const int nj = r.model.joint_count();
  const double expected = std::min(1.0, 0.3 * std::abs(rate(0.3 - kLag)));
  for (int j = 0; j < nj; ++j) {
    const auto& d = none[static_cast<std::size_t>(300 * nj + j)];
    EXPECT_NEAR(std::max(d[0], d[2]), expected, 0.3 * 0.005 * kPeak) << r.pm.joints[static_cast<std::size_t>(j)].name;
  }
}

// Joint control outside the walking controller (the joint_step task) the same way.
TEST(JointControl, FeedbackTakesTheRateFromTheAnglesNotTheVelocityReading) {
  const auto r = test::pneumatic_robot5();
  seam::Sensors s(seam::layout_of(r.model));
  VelocityEstimator rates(r.model.joint_count(), kCutoff);
  std::vector<control::JointFeedback> fb(static_cast<std::size_t>(r.model.joint_count()));
  for (int k = 0; k < 3; ++k) {
    s.time = {k, k * kDt};  // NOLINT: Ticks from int
    for (auto& js : s.joints()) {
      js.angle = 0.001 * k;  // 1 rad/s
      js.velocity = 1e3;
    }
    control::feedback_from_sensors(s, r.pm, rates, fb);
  }
  const double a = -std::expm1(-2 * kPi * kCutoff * kDt);
  EXPECT_NEAR(fb[0].qdot, a + (1 - a) * a, 1e-12);  // two filter steps towards 1 rad/s
  dsl::JointControlConfig cfg;
  cfg.kind = dsl::JointControlKind::PD;
  const auto needs = control::joint_control_needs(control::make_controller(cfg, false, r.pm), seam::layout_of(r.model));
  for (const auto& reads : needs.reads) EXPECT_FALSE(reads.contains(seam::JointSensor::Velocity));
}

// The simulated Robot V declares no velocity sensor, so no controller can come to rely on one.
TEST(BulletPlant, DeclaresNoVelocitySensorAsRobotV) {
  const auto r = test::pneumatic_robot5();
  for (bool pneumatics : {true, false}) {
    const auto d = sim::BulletPlant::declaration(seam::layout_of(r.model), pneumatics);
    for (const auto& m : d.measures) {
      EXPECT_TRUE(m.contains(seam::JointSensor::Angle));
      EXPECT_FALSE(m.contains(seam::JointSensor::Velocity));
    }
  }
}

}  // namespace
}  // namespace blaberus
