// Force-map CSV reading (with its errors) and the Levenberg-Marquardt fits.
#include <gtest/gtest.h>

#include <fstream>

#include "pneumatics/force_map.h"
#include "pneumatics_test_robot.h"

namespace blaberus::pneumatics {
namespace {

namespace fs = std::filesystem;
const fs::path kData = test::source_dir() / "scenarios/data/festo_dmsp20_force_map.csv";

fs::path write_temp(const std::string& name, const std::string& text) {
  const auto dir = test::fresh_temp_dir("fit");
  fs::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

TEST(ForceMapCsv, ReadsTheShippedDataWithItsSource) {
  const auto map = read_force_map(kData, 0.3);
  EXPECT_EQ(map.points.size(), 36u);
  EXPECT_EQ(map.pressures().size(), 6u);
  EXPECT_DOUBLE_EQ(map.pressures().front(), 146e3);  // gauge, Pa
  bool cites = false;
  for (const auto& c : map.comments) cites = cites || c.find("Martens") != std::string::npos;
  EXPECT_TRUE(cites);
  EXPECT_NEAR(map.points[0].h, (300.0 - 296.0) / 300.0, 1e-12);
  EXPECT_EQ(map.points[0].force, 273.0);
  EXPECT_EQ(map.points[0].line, 7);
}

void expect_csv_error(const std::string& text, int line, const std::string& words) {
  const auto p = write_temp("bad.csv", text);
  try {
    (void)read_force_map(p, 0.3);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    const auto& d = e.diagnostics().front();
    EXPECT_EQ(d.loc.file, p.string());
    EXPECT_EQ(d.loc.line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(ForceMapCsv, BadFilesNameFileAndLine) {
  expect_csv_error("p,l,f\n1,2,3\n", 1, "expected the header");
  expect_csv_error("# c\npressure_kPa,length_mm,force_N\n146,296\n", 3, "expected 3 values");
  expect_csv_error("pressure_kPa,length_mm,force_N\n146,296,273\nabc,296,1\n", 3, "'abc' is not a number");
  expect_csv_error("pressure_kPa,length_mm,force_N\n-5,296,273\n", 2, "negative pressure");
  expect_csv_error("pressure_kPa,length_mm,force_N\n146,0,273\n", 2, "is not a length");
  expect_csv_error("pressure_kPa,length_mm,force_N\n146,296,nan\n", 2, "'nan' is not a number");
  expect_csv_error("pressure_kPa,length_mm,force_N\n", 1, "no data rows");
  expect_csv_error("# only a comment\n", 1, "no header");
  expect_csv_error(std::string("pressure_kPa,length_mm,force_N\n1\0,2,3\n", 38), 2, "NUL");
}

TEST(Fit, RecoversKnownSarosiCoefficientsFromSyntheticData) {
  MuscleType truth = test::pneumatic_robot5().pm.types[0];
  truth.sarosi = {1.2e-4, 400.0, -50.0, -8e-3, 2.6e-3, -300.0, 0.0};
  ForceMap map;
  map.nominal_length = 0.3;
  for (double p : {150e3, 250e3, 400e3, 550e3, 700e3})
    for (double h : {0.0, 0.04, 0.08, 0.12, 0.16, 0.2}) {
      ForceMapPoint pt;
      pt.p_gauge = p;
      pt.h = h;
      pt.force = std::max(0.0, muscle_force(truth, dsl::ForceModelKind::Sarosi, p, h));
      map.points.push_back(pt);
    }
  MuscleType start = truth;
  start.has_sarosi = false;  // from the fit's own starting guess
  const auto r = fit_force_model(map, start, dsl::ForceModelKind::Sarosi);
  EXPECT_LT(r.rmse_in_sample, 0.5);
  EXPECT_LT(r.rmse_cross, 5.0);
}

TEST(Fit, ShippedRobotVParametersAreTheFitOfTheDmsp20Data) {
  const auto r = test::pneumatic_robot5();
  const auto map = read_force_map(kData, 0.3);
  for (const auto k : {dsl::ForceModelKind::TonduLopez, dsl::ForceModelKind::Sarosi}) {
    const auto fit = fit_force_model(map, r.pm.types[0], k);
    EXPECT_NEAR(force_rmse(r.pm.types[0], k, map.points), fit.rmse_in_sample, 0.01) << dsl::enum_name(k);
    EXPECT_GE(fit.rmse_cross, fit.rmse_in_sample) << dsl::enum_name(k);
    EXPECT_EQ(fit.cross_by_pressure.size(), 6u);
  }
  // and the data-fitted model is the better one by far
  EXPECT_LT(force_rmse(r.pm.types[0], dsl::ForceModelKind::Sarosi, map.points), 10.0);
  EXPECT_GT(force_rmse(r.pm.types[0], dsl::ForceModelKind::TonduLopez, map.points), 50.0);
}

TEST(FitCommand, PrintsBothErrorsForBothModels) {
  const auto r = test::run_cli("pneumatics fit --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  for (const char* m : {"tondu_lopez", "sarosi"}) {
    ASSERT_TRUE(j.contains(m)) << r.output;
    EXPECT_GT(j[m]["rmse_leave_one_pressure_out_N"].get<double>(), 0.0);
    EXPECT_GE(j[m]["rmse_leave_one_pressure_out_N"].get<double>(), j[m]["rmse_in_sample_N"].get<double>());
  }
  const auto bad = test::run_cli("pneumatics fit --data tests/data/bad/csv/bad_number.csv");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("bad_number.csv:5:"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace blaberus::pneumatics
