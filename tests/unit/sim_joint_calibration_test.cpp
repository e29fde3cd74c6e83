// Robot V's joint sensor calibration (the seed's table 11, hardware/robot5_joint_calibration.csv):
// the shipped file maps every joint's final ROM into the 8-bit A/D's counts, a bad file is an
// InputError naming its line, and the sensor model reads each angle as the inverse map of an
// integer count.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>

#include "assemble/scenario_sensors.h"
#include "common/errors.h"
#include "model/joint_calibration.h"
#include "sim/sensor_model.h"
#include "tasks/task.h"
#include "test_support.h"

namespace blaberus {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::filesystem::path shipped() { return test::source_dir() / "hardware/robot5_joint_calibration.csv"; }

dsl::RobotConfig robot5_config() { return dsl::load_robot(test::robot5_file()); }

// The shipped file with `edit` applied to its text, written to a temporary file.
std::filesystem::path edited(const std::string& name, const std::function<void(std::string&)>& edit) {
  std::ifstream in(shipped());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  edit(text);
  const auto dir = test::fresh_temp_dir("calibration");
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file;
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

int line_of(const std::filesystem::path& file, const std::string& start) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.rfind(start, 0) == 0) return n;
  return -1;
}

// The InputError's text, which must name file:line.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(JointCalibration, TheShippedTableHasEveryJointOfRobotVOnce) {
  const auto t = model::load_joint_calibration(shipped());
  ASSERT_EQ(t.rows.size(), 24u);
  const auto m = test::robot5();
  const auto maps = model::adc_maps(t, m);
  ASSERT_EQ(maps.size(), 24u);
  for (const auto& r : t.rows) EXPECT_EQ(r.index, &r - t.rows.data()) << "table 11 numbers its rows 0..23 in order";
  // Rows 19-23 are printed "Right Rear" and read as the right front leg.
  EXPECT_EQ(t.rows[19].label, "GA of Right Rear");
  EXPECT_EQ(t.rows[19].joint, "RF.gamma");
  EXPECT_EQ(t.rows[23].joint, "RF.ft");
  EXPECT_EQ(t.rows[19].convention, model::AngleConvention::Appendix);
  EXPECT_EQ(t.rows[4].convention, model::AngleConvention::Appendix);  // LF.gamma
  // RF.gamma in the appendix convention: gamma + 32.16 deg, so -32.16 deg (appendix 0) reads b.
  const model::LegModel& rf = m.leg("RF");
  EXPECT_NEAR(maps[static_cast<std::size_t>(rf.first_joint)].count(-32.16226 * kDeg), 125.9083, 1e-6);
  // RF.ft (row 23) in engine angles: 10 deg reads b + 10 m.
  EXPECT_NEAR(maps[static_cast<std::size_t>(rf.first_joint + 4)].count(10 * kDeg), 115.6756 + 10 * 1.0667, 1e-9);
  // A left leg in its own (mirrored) signs: LF.ft at -10 deg reads b - 10 m.
  const model::LegModel& lf = m.leg("LF");
  EXPECT_NEAR(maps[static_cast<std::size_t>(lf.first_joint + 4)].count(-10 * kDeg), 152.8622 + 10 * 2.5276, 1e-9);
}

// (a) Every joint's final ROM (table 12) reads inside the 8-bit A/D through table 11: 20 joints
// strictly, four within the 3 deg the robot file allows (their readings saturate at the end).
TEST(JointCalibration, EveryJointsFinalRomMapsInside0To255) {
  const auto t = model::load_joint_calibration(shipped());
  const auto cfg = robot5_config();
  const auto m = test::robot5();
  const auto maps = model::adc_maps(t, m);
  const auto& final_rom = cfg.rom.at("final");
  int strictly = 0;
  for (const auto& leg : m.legs)
    for (int j = 0; j < leg.dof(); ++j) {
      const std::string name = leg.name + "." + leg.joints[static_cast<std::size_t>(j)];
      const auto& r = final_rom.at(leg.name).at(leg.joints[static_cast<std::size_t>(j)]);
      const auto& map = maps[static_cast<std::size_t>(leg.first_joint + j)];
      const auto [a, b] = model::rom_counts(map, r[0].si, r[1].si);
      const double lo = std::min(a, b), hi = std::max(a, b);
      const double slack = 3 * kDeg * std::abs(map.gain);
      EXPECT_GE(lo, -slack) << name;
      EXPECT_LE(hi, 255 + slack) << name;
      if (lo >= 0 && hi <= 255) ++strictly;
      else EXPECT_TRUE(name == "LF.gamma" || name == "LF.alpha" || name == "RF.alpha" || name == "RM.cf") << name << " reads " << lo << ".." << hi;
    }
  EXPECT_EQ(strictly, 20);
  EXPECT_NO_THROW(model::check_rom_fits(t, m, cfg, "final", 3 * kDeg));
  // Without the tolerance exactly those four are named; in the engine convention gamma fails too.
  const std::string strict = error_of([&] { model::check_rom_fits(t, m, cfg, "final", 0); });
  for (const char* j : {"LF.gamma", "LF.alpha", "RF.alpha", "RM.cf"}) EXPECT_NE(strict.find(j), std::string::npos) << strict;
  EXPECT_EQ(strict.find("RF.gamma"), std::string::npos) << strict;
  const auto engine_gamma = edited("engine_gamma.csv", [](std::string& s) {
    replace(s, "19,GA of Right Rear,RF.gamma,125.9083,3.2006,appendix", "19,GA of Right Rear,RF.gamma,125.9083,3.2006,engine");
  });
  const std::string e = error_of([&] { model::check_rom_fits(model::load_joint_calibration(engine_gamma), m, cfg, "final", 3 * kDeg); });
  EXPECT_NE(e.find("RF.gamma"), std::string::npos) << e;
  EXPECT_NE(e.find(engine_gamma.string() + ":" + std::to_string(line_of(engine_gamma, "19,"))), std::string::npos) << e;
}

// (d) A bad file: InputError naming file:line and what.
TEST(JointCalibration, ABadFileIsAnInputErrorNamingFileAndLine) {
  const auto m = test::robot5();
  const auto cfg = robot5_config();
  struct Case {
    const char* name;
    std::string from, to, expect;
  };
  const std::vector<Case> cases{
      {"non_numeric.csv", "7,AL of Left Middle,LM.alpha,189.3786,", "7,AL of Left Middle,LM.alpha,18x9.3786,", "b '18x9.3786' is not a number"},
      {"zero_m.csv", "16,Al of Right Middle,RM.alpha,300.8938,-6.9366,", "16,Al of Right Middle,RM.alpha,300.8938,0,", "m is 0"},
      {"columns.csv", "5,FT of Left Middle,LM.ft,215.8173,-0.7988,engine,", "5,FT of Left Middle,LM.ft,215.8173,-0.7988", "5 fields, expected 7"},
      {"convention.csv", "9,FT of Left Rear,LR.ft,140.7046,-1.9579,engine", "9,FT of Left Rear,LR.ft,140.7046,-1.9579,degrees", "convention 'degrees'"},
      {"twice.csv", "11,BE of Left Rear,LR.beta,", "11,BE of Left Rear,LM.beta,", "joint LM.beta again"},
  };
  for (const auto& c : cases) {
    const auto file = edited(c.name, [&](std::string& s) { replace(s, c.from, c.to); });
    const int line = line_of(file, c.to.substr(0, c.to.find(',') + 1));
    ASSERT_GT(line, 0);
    const std::string e = error_of([&] { (void)model::load_joint_calibration(file); });
    EXPECT_NE(e.find(file.string() + ":" + std::to_string(line)), std::string::npos) << c.name << ": " << e;
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.name << ": " << e;
  }
  // A missing row: the file and the joint.
  const auto missing = edited("missing.csv", [](std::string& s) { replace(s, "13,CF of Right Rear,RR.cf,202.2528,-2.9453,engine,\n", ""); });
  const std::string e = error_of([&] { (void)model::adc_maps(model::load_joint_calibration(missing), m); });
  EXPECT_NE(e.find(missing.string()), std::string::npos) << e;
  EXPECT_NE(e.find("no calibration row for joint RR.cf"), std::string::npos) << e;
  // A joint whose ROM reads outside 0..255: its row's line, the joint and where it reads.
  const auto outside = edited("outside.csv", [](std::string& s) {
    replace(s, "14,FT of Right Rear,RR.ft,100.4080,2.7494,", "14,FT of Right Rear,RR.ft,200.4080,2.7494,");
  });
  const std::string o = error_of([&] { model::check_rom_fits(model::load_joint_calibration(outside), m, cfg, "final", 3 * kDeg); });
  EXPECT_NE(o.find(outside.string() + ":" + std::to_string(line_of(outside, "14,"))), std::string::npos) << o;
  EXPECT_NE(o.find("RR.ft"), std::string::npos) << o;
  EXPECT_NE(o.find("outside the A/D's 0..255"), std::string::npos) << o;
  // No file at all.
  EXPECT_THROW((void)model::load_joint_calibration(test::source_dir() / "hardware/none.csv"), InputError);
}

// (d) Through the CLI: exit code 2 and the file:line on the way out.
TEST(JointCalibration, TheCliRefusesABadCalibrationWithExitCode2) {
  const auto bad = edited("cli_bad.csv", [](std::string& s) { replace(s, "0,FT of Left Front,LF.ft,152.8622,", "0,FT of Left Front,LF.ft,abc,"); });
  const auto r = test::run_cli("run scenarios/air_walking_tripod.yaml --set walking.duration=0.1s --set walking.settle=0s --set robot.sensors.calibration=" + bad.string() +
                               " --quiet --output-root " + (bad.parent_path() / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.string() + ":" + std::to_string(line_of(bad, "0,"))), std::string::npos) << r.output;
}

// (e) The quantisation: every reading is the inverse map of an integer count, within half a count
// of the angle inside the A/D's span, and the span's ends outside it.
TEST(JointCalibration, AReadingIsTheInverseMapOfAnIntegerCountWithinHalfACount) {
  const auto m = test::robot5();
  const auto maps = model::adc_maps(model::load_joint_calibration(shipped()), m);
  dsl::SensorModelConfig cfg;
  cfg.enabled = true;
  sim::SensorModel sm(cfg, maps, 1e6, 1);
  seam::Sensors s(seam::layout_of(m));
  double worst = 0;
  int inside = 0;
  for (int j = 0; j < m.joint_count(); ++j) {
    const auto& map = maps[static_cast<std::size_t>(j)];
    EXPECT_DOUBLE_EQ(sm.angle_resolution(j), 1 / std::abs(map.gain));
    const auto [lo, hi] = sm.calibrated_range(j);
    for (double q = lo - 0.1; q <= hi + 0.1; q += 0.000913) {
      s.joint(j).angle = q;
      sm.reset();  // no lag: each reading on its own
      sm.apply(s, 0.001);
      const double reading = *s.joint(j).angle;
      const double count = map.count(reading);
      EXPECT_NEAR(count, std::round(count), 1e-6) << j << " " << q;
      EXPECT_GE(std::round(count), 0);
      EXPECT_LE(std::round(count), 255);
      if (q < lo || q > hi) {
        EXPECT_NEAR(reading, q < lo ? lo : hi, 1e-9) << "saturates: " << j << " " << q;
        continue;
      }
      ++inside;
      const double err_counts = std::abs(map.count(q) - count);
      EXPECT_LE(err_counts, 0.5 + 1e-9) << j << " " << q;
      worst = std::max(worst, err_counts);
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(worst, 0.49);  // the rounding really happens
}

// The scenario's sensor model: on by default in walking and reading through table 11; off in the
// other tasks and when switched off.
TEST(JointCalibration, WalkingReadsThroughTable11ByDefault) {
  const auto loaded = dsl::load_scenario(test::source_dir() / "scenarios/air_walking_tripod.yaml");
  ASSERT_FALSE(loaded.scenario.dynamics.sensors.enabled.has_value()) << "the shipped scenario relies on the default";
  EXPECT_TRUE(dsl::sensors_enabled(loaded.scenario));
  const auto m = tasks::compile_and_validate(loaded);
  const auto maps = model::adc_maps(model::load_joint_calibration(shipped()), m);
  // As printed with robot.sensors.rezero off.
  const auto printed = dsl::load_scenario(test::source_dir() / "scenarios/air_walking_tripod.yaml", {dsl::parse_override("robot.sensors.rezero=false")});
  const auto smp = assemble::scenario_sensor_model(printed, m, nullptr);
  ASSERT_NE(smp, nullptr);
  for (int j = 0; j < m.joint_count(); ++j) {
    EXPECT_DOUBLE_EQ(smp->angle_map(j).offset, maps[static_cast<std::size_t>(j)].offset) << j;
    EXPECT_DOUBLE_EQ(smp->angle_map(j).gain, maps[static_cast<std::size_t>(j)].gain) << j;
  }
  // Re-zeroed (the default): the gains stay table 11's; an offset moves only where the run's ROM
  // (design) reads beyond 0..255 as printed, and then just enough to read all of it.
  const auto sm = assemble::scenario_sensor_model(loaded, m, nullptr);
  ASSERT_NE(sm, nullptr);
  int moved = 0;
  for (const auto& leg : m.legs)
    for (int k = 0; k < leg.dof(); ++k) {
      const int j = leg.first_joint + k;
      const auto& rom = leg.rom[static_cast<std::size_t>(k)];
      const auto& table = maps[static_cast<std::size_t>(j)];
      EXPECT_DOUBLE_EQ(sm->angle_map(j).gain, table.gain) << j;
      const double lo = std::min(table.count(rom.min), table.count(rom.max)), hi = std::max(table.count(rom.min), table.count(rom.max));
      const bool fits = lo >= 0 && hi <= 255;
      if (fits) EXPECT_DOUBLE_EQ(sm->angle_map(j).offset, table.offset) << j;
      moved += !fits;
      const auto& mz = sm->angle_map(j);
      EXPECT_GE(std::min(mz.count(rom.min), mz.count(rom.max)), -1e-9) << j;
      EXPECT_LE(std::max(mz.count(rom.min), mz.count(rom.max)), 255 + 1e-9) << j;
      if (!fits) EXPECT_NEAR(std::min(std::abs(std::min(mz.count(rom.min), mz.count(rom.max))), std::abs(std::max(mz.count(rom.min), mz.count(rom.max)) - 255)), 0.0, 1e-9) << j << ": just enough";
    }
  EXPECT_EQ(moved, 9) << "the design ROM reaches beyond table 11's span on nine joints";
  const auto off = dsl::load_scenario(test::source_dir() / "scenarios/air_walking_tripod.yaml", {dsl::parse_override("dynamics.sensors.enabled=false")});
  EXPECT_EQ(assemble::scenario_sensor_model(off, m, nullptr), nullptr);
  EXPECT_FALSE(dsl::sensors_enabled(dsl::load_scenario(test::source_dir() / "scenarios/joint_step.yaml").scenario));
  // 10 bits: the same voltage span in four times as many counts.
  const auto fine = dsl::load_scenario(test::source_dir() / "scenarios/air_walking_tripod.yaml", {dsl::parse_override("dynamics.sensors.bits=10")});
  const auto smf = assemble::scenario_sensor_model(fine, m, nullptr);
  EXPECT_NEAR(smf->angle_map(3).gain, maps[3].gain * 1023 / 255, 1e-9);
  EXPECT_NEAR(smf->calibrated_range(3).first, sm->calibrated_range(3).first, 1e-12);
}

}  // namespace
}  // namespace blaberus
