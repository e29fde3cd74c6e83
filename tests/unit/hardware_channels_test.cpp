// The hardware backend's data files and its safety layer, without a board: the shipped channel
// map and pressure calibration, their error messages, the interlock under random commands, the
// guard's limits, and the plausibility checks of the input channels.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "common/errors.h"
#include "plant/calibration.h"
#include "plant/channel_map.h"
#include "plant/input_monitor.h"
#include "plant/output_guard.h"
#include "seam/plant_layout.h"
#include "test_support.h"

namespace blaberus {
namespace {

using hardware::ChannelMap;

const seam::PlantLayout& layout() {
  static const seam::PlantLayout l = seam::layout_of(test::robot5());
  return l;
}

std::filesystem::path shipped(const char* f) { return test::source_dir() / "hardware/robot5" / f; }

// The shipped map with one line replaced, written to a temporary file.
std::filesystem::path edited_map(const std::string& from, const std::string& to, const std::string& name) {
  std::ifstream in(shipped("channel_map.csv"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const auto dir = test::fresh_temp_dir("channels");
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::filesystem::path& p) {
  try {
    (void)hardware::load_channel_map(p, layout());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HardwareChannels, ShippedMapCoversEveryJointSignalOnce) {
  const ChannelMap m = hardware::load_channel_map(shipped("channel_map.csv"), layout());
  EXPECT_EQ(m.outputs, 96);
  EXPECT_EQ(m.inputs, 96);
  std::vector<int> seen(96, 0);
  for (const int c : m.output_of_valve) ++seen.at(static_cast<std::size_t>(c));
  for (const int n : seen) EXPECT_EQ(n, 1);
  // Table 11's index 0 is LF.ft: its flexor inlet is output 0 and its side-a angle input 0.
  const int lf_ft = layout().find_joint("LF.ft");
  EXPECT_EQ(m.output_of_valve[static_cast<std::size_t>(seam::valve_index(lf_ft, seam::Muscle::Flexor, seam::Valve::Inlet))], 0);
  EXPECT_EQ(m.joints[static_cast<std::size_t>(lf_ft)].angle[0], 0);
  EXPECT_EQ(m.joints[static_cast<std::size_t>(lf_ft)].angle[1], 24);
  EXPECT_EQ(m.find_input("LF.ft.pressure.extensor"), 49);
  EXPECT_EQ(m.find_input("17"), 17);
  EXPECT_EQ(m.find_input("RF.nope"), -1);
}

TEST(HardwareChannels, BadRowsNameTheirFileLineAndColumn) {
  auto e = error_of(edited_map("0,output,LF.ft,flexor.inlet", "0,output,LF.knee,flexor.inlet", "joint.csv"));
  EXPECT_NE(e.find("joint.csv:9:10"), std::string::npos) << e;
  EXPECT_NE(e.find("'LF.knee' is not a joint"), std::string::npos) << e;
  e = error_of(edited_map("1,output,LF.ft,flexor.outlet", "0,output,LF.ft,flexor.outlet", "twice.csv"));
  EXPECT_NE(e.find("output channel 0 is already used on line 9"), std::string::npos) << e;
  e = error_of(edited_map("1,output,LF.ft,flexor.outlet", "1,output,LF.ft,flexor.valve", "signal.csv"));
  EXPECT_NE(e.find("'flexor.valve' is not an output signal"), std::string::npos) << e;
  e = error_of(edited_map("1,output,LF.ft,flexor.outlet", "# gone", "missing.csv"));
  EXPECT_NE(e.find("LF.ft.flexor.outlet has no output channel"), std::string::npos) << e;
  e = error_of(edited_map("channel,direction,joint,signal", "channel,joint,signal", "header.csv"));
  EXPECT_NE(e.find("the header is"), std::string::npos) << e;
  e = error_of(edited_map("0,output,LF.ft,flexor.inlet", "x,output,LF.ft,flexor.inlet", "number.csv"));
  EXPECT_NE(e.find("number.csv:9:1"), std::string::npos) << e;
}

TEST(HardwareChannels, PressureCalibrationIsTheSeedsRigLine) {
  const auto cal = hardware::load_pressure_calibration(shipped("pressure_calibration.csv"), layout());
  ASSERT_EQ(cal.lines.size(), 48u);
  const hardware::ChannelCalibration cc(std::vector<model::AdcMap>(24, model::AdcMap{128, 100}), cal, 8, 101325.0);
  // y = 0.3712 x - 6.9159 psi gauge: 100 counts read 30.2 psi gauge.
  EXPECT_NEAR((cc.pressure(0, 100) - 101325.0) / 6894.757293168, 0.3712 * 100 - 6.9159, 1e-9);
  EXPECT_NEAR(cc.vented_count(0), 6.9159 / 0.3712, 1e-9);
  EXPECT_NEAR(cc.pressure_count(3, cc.pressure(3, 200)), 200, 1e-9);
  // Side b is the mirror image of side a.
  EXPECT_NEAR(cc.angle_count(2, 1, 0.1), 255 - cc.angle_count(2, 0, 0.1), 1e-12);
  EXPECT_NEAR(cc.angle(2, 1, cc.angle_count(2, 1, 0.3)), 0.3, 1e-12);
}

TEST(HardwareChannels, PressureCalibrationErrorsNameTheRow) {
  const auto dir = test::fresh_temp_dir("pressure");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "p.csv") << "line,m,b\nRF.gamma.flexor,-1,0\n";
  try {
    (void)hardware::load_pressure_calibration(dir / "p.csv", layout());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.csv:2:17"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "q.csv") << "line,m,b\nRF.gamma.flexor,0.37,-6.9\n";
  try {
    (void)hardware::load_pressure_calibration(dir / "q.csv", layout());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no row"), std::string::npos) << e.what();
  }
}

// A property of the safety layer: whatever sequence of duties a controller asks for, no muscle
// ever has its inlet and outlet open at once, every duty is in [0, 1], and no duty opens further
// than the rate limit allows in one cycle.
TEST(HardwareSafety, InterlockHoldsForRandomCommandSequences) {
  hardware::GuardSettings s;
  s.joints.assign(24, {-1.0, 1.0, 1.0});
  s.max_line_pressure = 7e5;
  s.max_step = 0.2;
  hardware::OutputGuard guard(s);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> duty(-0.5, 1.5), angle(-1.5, 1.5), pressure(1e5, 8e5);
  std::vector<double> want(96), out(96), previous(96, 0.0), q(24), p(48);
  for (int step = 0; step < 20000; ++step) {
    for (auto& d : want) d = duty(rng);
    if (step % 97 == 0) want[static_cast<std::size_t>(step % 96)] = std::numeric_limits<double>::quiet_NaN();
    for (auto& a : q) a = angle(rng);
    for (auto& x : p) x = pressure(rng);
    guard.apply(want, q, p, out);
    for (std::size_t v = 0; v < 96; v += 2) {
      ASSERT_FALSE(out[v] > 0 && out[v + 1] > 0) << "step " << step << " muscle " << v / 2;
    }
    for (std::size_t v = 0; v < 96; ++v) {
      ASSERT_GE(out[v], 0.0);
      ASSERT_LE(out[v], 1.0);
      ASSERT_LE(out[v] - previous[v], s.max_step + 1e-12) << "step " << step << " valve " << v;
    }
    previous = out;
  }
  EXPECT_GT(guard.counts().rate_limited, 0u);
  EXPECT_GT(guard.counts().soft_limited, 0u);
  EXPECT_GT(guard.counts().pressure_limited, 0u);
}

TEST(HardwareSafety, InterlockKeepsTheNetFlow) {
  std::vector<double> d{0.7, 0.2, 0.1, 0.4};
  hardware::interlock(d);
  EXPECT_DOUBLE_EQ(d[0], 0.5);
  EXPECT_DOUBLE_EQ(d[1], 0.0);
  EXPECT_DOUBLE_EQ(d[2], 0.0);
  EXPECT_NEAR(d[3], 0.3, 1e-15);
}

TEST(HardwareSafety, SoftLimitAndPressureLimitCloseOnlyTheInletThatMakesItWorse) {
  hardware::GuardSettings s;
  s.joints.assign(1, {-0.5, 0.5, 1.0});  // the flexor raises the angle
  s.max_line_pressure = 5e5;
  hardware::OutputGuard guard(s);
  const std::vector<double> want{0.8, 0.0, 0.6, 0.0};
  std::vector<double> out(4);
  guard.apply(want, std::vector<double>{0.6}, std::vector<double>{2e5, 2e5}, out);
  EXPECT_EQ(out[0], 0.0);  // beyond max: the flexor's inlet is held closed
  EXPECT_EQ(out[2], 0.6);  // the extensor may still pull it back
  guard.apply(want, std::vector<double>{-0.6}, std::vector<double>{2e5, 2e5}, out);
  EXPECT_EQ(out[0], 0.8);
  EXPECT_EQ(out[2], 0.0);
  guard.apply(want, std::vector<double>{0.0}, std::vector<double>{6e5, 2e5}, out);
  EXPECT_EQ(out[0], 0.0);  // the flexor line is over pressure
  EXPECT_EQ(out[2], 0.6);
  EXPECT_EQ(guard.counts().soft_limited, 2u);
  EXPECT_EQ(guard.counts().pressure_limited, 1u);
}

struct MonitorRig {
  ChannelMap map = hardware::load_channel_map(shipped("channel_map.csv"), layout());
  hardware::ChannelCalibration cal{std::vector<model::AdcMap>(24, model::AdcMap{128, 100}),
                                   hardware::load_pressure_calibration(shipped("pressure_calibration.csv"), layout()), 8, 101325.0};
  hardware::InputMonitor monitor{map, cal, {0.05, 0.5, 8, 0.1}};
  std::vector<std::uint16_t> counts;
  MonitorRig() {
    counts.assign(96, 0);
    for (int j = 0; j < 24; ++j) {
      const auto& jc = map.joints[static_cast<std::size_t>(j)];
      counts[static_cast<std::size_t>(jc.angle[0])] = 128;
      counts[static_cast<std::size_t>(jc.angle[1])] = 127;
      counts[static_cast<std::size_t>(jc.pressure[0])] = counts[static_cast<std::size_t>(jc.pressure[1])] = 19;
    }
  }
};

TEST(HardwarePlausibility, OneSideAtAnEndIsADisconnectedSensorBothSidesAreAJointBeyondItsSpan) {
  MonitorRig r;
  const int a = r.map.find_input("RF.beta.angle.a"), b = r.map.find_input("RF.beta.angle.b");
  r.counts[static_cast<std::size_t>(a)] = 255;
  EXPECT_EQ(r.monitor.check(r.counts, 0.0), "");
  EXPECT_EQ(r.monitor.check(r.counts, 0.04), "");  // not yet saturated_for
  const std::string m = r.monitor.check(r.counts, 0.06);
  EXPECT_NE(m.find("RF.beta.angle.a"), std::string::npos) << m;
  EXPECT_NE(m.find("disconnected"), std::string::npos) << m;
  MonitorRig both;
  both.counts[static_cast<std::size_t>(a)] = 255;
  both.counts[static_cast<std::size_t>(b)] = 0;
  EXPECT_EQ(both.monitor.check(both.counts, 0.0), "");
  EXPECT_EQ(both.monitor.check(both.counts, 1.0), "");
  MonitorRig line;
  line.counts[static_cast<std::size_t>(line.map.find_input("LM.cf.pressure.flexor"))] = 0;
  EXPECT_EQ(line.monitor.check(line.counts, 0.0), "");
  EXPECT_NE(line.monitor.check(line.counts, 0.1).find("LM.cf.pressure.flexor"), std::string::npos);
}

TEST(HardwarePlausibility, AChannelFrozenWhileItsPartnerMovesIsStuck) {
  MonitorRig r;
  const int a = r.map.find_input("LR.cf.angle.a"), b = r.map.find_input("LR.cf.angle.b");
  std::string m;
  for (int k = 0; k <= 60 && m.empty(); ++k) {
    r.counts[static_cast<std::size_t>(b)] = static_cast<std::uint16_t>(100 + (k % 2) * 3);  // the other side moves
    m = r.monitor.check(r.counts, 0.01 * k);
  }
  EXPECT_NE(m.find("LR.cf.angle.a"), std::string::npos) << m;
  EXPECT_NE(m.find("stuck"), std::string::npos) << m;
  (void)a;
  // A still joint (both sides unchanged) is not stuck.
  MonitorRig still;
  for (int k = 0; k <= 200; ++k) ASSERT_EQ(still.monitor.check(still.counts, 0.01 * k), "");
}

TEST(HardwarePlausibility, FusionAveragesAndFlagsDisagreement) {
  MonitorRig r;
  const int j = layout().find_joint("RM.alpha");
  const auto& jc = r.map.joints[static_cast<std::size_t>(j)];
  r.counts[static_cast<std::size_t>(jc.angle[0])] = 148;  // (148 - 128) / 100 = 0.2 rad
  r.counts[static_cast<std::size_t>(jc.angle[1])] = 255 - 138;  // mirrored: 0.1 rad
  EXPECT_NEAR(r.monitor.fused_angle(j, r.counts), 0.15, 1e-12);
  EXPECT_EQ(r.monitor.disagree()[static_cast<std::size_t>(j)], 0);
  r.counts[static_cast<std::size_t>(jc.angle[1])] = 255 - 108;  // -0.2 rad: 0.4 apart
  EXPECT_NEAR(r.monitor.fused_angle(j, r.counts), 0.0, 1e-12);
  EXPECT_EQ(r.monitor.disagree()[static_cast<std::size_t>(j)], 1);
}

}  // namespace
}  // namespace blaberus
