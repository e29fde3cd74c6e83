// Calibration fits (hardware/plant/calibration_fit.h): a line through noisy pairs recovers b and
// m, a pair off the line makes the fit poor, the pairs file names file:line:col for a bad cell,
// and the written files read back through the engine's own loaders with the fitted values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "common/errors.h"
#include "plant/calibration_fit.h"
#include "seam_test_layouts.h"

namespace blaberus::hardware {
namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("blaberus_fit_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(CalibrationFit, RecoversTheLineFromNoisyPairsAndFlagsAnOutlier) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.2);
  std::vector<CalibrationPair> pairs;
  for (double deg : {-30.0, -10.0, 0.0, 15.0, 30.0}) pairs.push_back({"RR.cf", 128 - 2.0 * deg + noise(rng), deg});
  auto fits = fit_channels(pairs, 1.0);
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_FALSE(fits[0].poor) << fits[0].problem;
  EXPECT_NEAR(angle_b(fits[0].fit), 128, 0.5);
  EXPECT_NEAR(angle_m(fits[0].fit), -2.0, 0.03);
  pairs.push_back({"RR.cf", 128, 20.0});  // read at mid span but measured at 20 deg
  fits = fit_channels(pairs, 1.0);
  EXPECT_TRUE(fits[0].poor);
  EXPECT_GT(fits[0].fit.max_residual, 1.0);
  EXPECT_THROW(fit_line({10, 10}, {0, 5}), RunError);  // no line through one reading
}

TEST(CalibrationFit, PairsFileErrorsNameFileLineAndColumn) {
  const auto bad = write("bad.csv", "# a comment\nchannel,reading,value\nRR.cf,12x,3\nRR.elbow,4,5\n");
  try {
    (void)load_calibration_pairs(bad, {"RR.cf"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(bad.string() + ":3:7"), std::string::npos) << m;
    EXPECT_NE(m.find(bad.string() + ":4:1"), std::string::npos) << m;
  }
  std::filesystem::remove(bad);
}

TEST(CalibrationFit, WrittenFilesReadBackThroughTheLoaders) {
  const auto layout = seam::testing::three_joint_layout();
  std::vector<CalibrationPair> pairs;
  for (double deg : {-20.0, 0.0, 20.0}) pairs.push_back({"RR.beta", 100 + 2.5 * deg, deg});
  for (double c : {19.0, 100.0, 200.0}) pairs.push_back({"RR.cf.flexor", c, 0.36 * c - 6.84});
  const auto fits = fit_channels(pairs, 1.0);
  // Joint rows: the fitted one in table 11's form, the others from the previous table.
  model::JointCalibrationTable previous;
  for (const char* j : {"RR.beta", "RR.cf", "RR.ft"}) {
    model::CalibrationRow row;
    row.index = static_cast<int>(previous.rows.size()) + 10;
    row.label = std::string("was ") + j;
    row.joint = j;
    row.b = 50;
    row.m = 1.5;
    previous.rows.push_back(row);
  }
  const auto jfile = write("joints.csv", joint_calibration_csv(fits, &previous, layout, "test"));
  const auto table = model::load_joint_calibration(jfile);
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.rows[0].joint, "RR.beta");
  EXPECT_NEAR(table.rows[0].b, 100, 1e-3);
  EXPECT_NEAR(table.rows[0].m, 2.5, 1e-4);
  EXPECT_EQ(table.rows[0].index, 10);
  EXPECT_DOUBLE_EQ(table.rows[1].b, 50);
  // Pressure lines: the fitted one, the rest as they were.
  PressureCalibration was;
  was.lines.assign(6, LineCalibration{});
  const auto pfile = write("pressures.csv", pressure_calibration_csv(fits, was, layout, "test"));
  const auto back = load_pressure_calibration(pfile, layout);
  EXPECT_NEAR(back.lines[2].m, 0.36, 1e-5);
  EXPECT_NEAR(back.lines[2].b, -6.84, 1e-4);
  EXPECT_DOUBLE_EQ(back.lines[0].m, 0.3712);
  std::filesystem::remove(jfile);
  std::filesystem::remove(pfile);
}

}  // namespace
}  // namespace blaberus::hardware
