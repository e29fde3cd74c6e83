// The air ramps' controller (control/pressure_ramp.h) on a toy line model: every line's demand is
// a straight line from where it read to its target, no step between two ticks larger than its
// slope allows (span / duration, capped by the rate limit), and the valve law opens the inlet or
// the outlet, never both, with both closed for a line that has no reading.
#include <gtest/gtest.h>

#include <cmath>

#include "control/pressure_ramp.h"
#include "seam_test_layouts.h"

namespace blaberus::control {
namespace {

constexpr double kAtm = 101325;

struct Rig {
  seam::PlantLayout layout = seam::testing::three_joint_layout();
  seam::Sensors sensors{layout};
  seam::Commands cmd{layout};
  std::vector<double> p = std::vector<double>(6, kAtm);
  void read() {
    sensors.clear();
    for (int j = 0; j < 3; ++j) sensors.joint(j).flexor_pressure = p[2 * j], sensors.joint(j).extensor_pressure = p[2 * j + 1];
  }
  // A line fills and empties at 400 kPa/s at full duty.
  void step(double dt) {
    for (int l = 0; l < 6; ++l) p[l] += 400e3 * dt * (cmd.joint(l / 2).duty[2 * (l % 2)] - cmd.joint(l / 2).duty[2 * (l % 2) + 1]);
  }
};

TEST(PressureRamp, DemandsRiseInAStraightLineNoFasterThanTheirSlopeAndTheLinesFollow) {
  Rig r;
  r.p[3] = kAtm + 50e3;  // one line starts charged
  const std::vector<double> target{kAtm + 200e3, kAtm + 100e3, kAtm + 300e3, kAtm + 50e3, kAtm, kAtm + 400e3};
  const PressureRampSettings s{.duration = 1.0, .max_rate = 300e3, .band = 20e3, .control_dt = 1e-3};
  PressureRamp ramp(target, kAtm, s);
  std::vector<double> previous;
  for (int k = 0; k < 1600; ++k) {
    r.read();
    ramp(r.sensors, r.cmd);
    const auto d = ramp.demands();
    for (int l = 0; l < 6; ++l) {
      const double slope = std::min(std::abs(target[l] - (l == 3 ? kAtm + 50e3 : kAtm)) / s.duration, s.max_rate);
      EXPECT_NEAR(ramp.slope(l), slope, 1e-6) << l;
      if (!previous.empty()) EXPECT_LE(std::abs(d[l] - previous[l]), slope * s.control_dt * (1 + 1e-9)) << "line " << l << " tick " << k;
    }
    for (int j = 0; j < 3; ++j)
      for (int m = 0; m < 2; ++m) EXPECT_FALSE(r.cmd.joint(j).duty[2 * m] > 0 && r.cmd.joint(j).duty[2 * m + 1] > 0);
    previous.assign(d.begin(), d.end());
    r.step(s.control_dt);
  }
  // The 400 kPa line is held to 300 kPa/s: it takes 4/3 s, the longest.
  EXPECT_NEAR(ramp.length(), 400.0 / 300.0, 1e-9);
  EXPECT_LE(ramp.largest_step(), 300e3 * 1e-3 * (1 + 1e-9));
  for (int l = 0; l < 6; ++l) {
    EXPECT_DOUBLE_EQ(ramp.demands()[l], target[l]);
    EXPECT_NEAR(r.p[l], target[l], 1e3) << l;
  }
}

TEST(PressureRamp, ALineWithoutAReadingHasBothValvesClosed) {
  Rig r;
  PressureRamp ramp(std::vector<double>(6, kAtm + 100e3), kAtm, {});
  r.read();
  r.sensors.joint(1).extensor_pressure.reset();
  ramp(r.sensors, r.cmd);
  EXPECT_EQ(r.cmd.joint(1).duty[2], 0.0);
  EXPECT_EQ(r.cmd.joint(1).duty[3], 0.0);
  r.read();
  for (int k = 0; k < 100; ++k) ramp(r.sensors, r.cmd);
  EXPECT_GT(r.cmd.joint(1).duty[2], 0.0);  // with a reading it fills
}

}  // namespace
}  // namespace blaberus::control
