// The comparison with the animal's walking range (seed 9.5, table 13) on cases worked by hand:
// a joint that sweeps 0..30 deg against an animal range of -5..20 deg is 5 deg short at the low
// end, covers the high end and 80 % of the range; samples outside the window or NaN do not
// count. Then the walking task's writer on a synthetic trace in the cockroach convention, and
// the animal history reader's refusals, each at its line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "analysis/animal_history_csv.h"
#include "analysis/animal_range.h"
#include "common/errors.h"
#include "common/text.h"
#include "tasks/animal_comparison.h"
#include "test_support.h"

namespace blaberus {
namespace {

namespace fs = std::filesystem;
using namespace analysis;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRad = std::numbers::pi / 180.0;

// 0..10 s at 10 Hz; the angle follows a triangle 0 -> 30 -> 0 deg with period 2 s.
std::vector<double> times() {
  std::vector<double> t;
  for (int k = 0; k <= 100; ++k) t.push_back(0.1 * k);
  return t;
}
double triangle(double t) {
  const double p = std::fmod(t, 2.0);
  return p < 1.0 ? 30.0 * p : 30.0 * (2.0 - p);
}

TEST(AnimalRange, AJointSweeping0To30AgainstMinus5To20IsShort5DegAtTheLowEnd) {
  const auto r = range_shortfall({0, 30}, {-5, 20}, 1.0);
  EXPECT_DOUBLE_EQ(r.short_low, 5.0);
  EXPECT_DOUBLE_EQ(r.short_high, 0.0);
  EXPECT_DOUBLE_EQ(r.coverage, 20.0 / 25.0);
  EXPECT_TRUE(r.short_of);
}

TEST(AnimalRange, CoveringBothEndsIsNotShort) {
  const auto r = range_shortfall({-10, 40}, {0, 30}, 1.0);
  EXPECT_DOUBLE_EQ(r.short_low, 0.0);
  EXPECT_DOUBLE_EQ(r.short_high, 0.0);
  EXPECT_DOUBLE_EQ(r.coverage, 1.0);
  EXPECT_FALSE(r.short_of);
}

TEST(AnimalRange, ARangeBesideTheAnimalsCoversNothing) {
  const auto above = range_shortfall({50, 60}, {0, 30}, 1.0);
  EXPECT_DOUBLE_EQ(above.short_low, 50.0);  // the robot's lowest angle is 50 deg above the animal's
  EXPECT_DOUBLE_EQ(above.short_high, 0.0);
  EXPECT_DOUBLE_EQ(above.coverage, 0.0);
  const auto below = range_shortfall({-60, -40}, {0, 30}, 1.0);
  EXPECT_DOUBLE_EQ(below.short_low, 0.0);
  EXPECT_DOUBLE_EQ(below.short_high, 70.0);
  EXPECT_DOUBLE_EQ(below.coverage, 0.0);
}

TEST(AnimalRange, TheToleranceDecidesWhatCountsAsShort) {
  EXPECT_FALSE(range_shortfall({0.5, 30}, {0, 20}, 1.0).short_of);
  EXPECT_TRUE(range_shortfall({1.5, 30}, {0, 20}, 1.0).short_of);
  EXPECT_DOUBLE_EQ(range_shortfall({1.5, 30}, {0, 20}, 1.0).short_low, 1.5);
}

TEST(AnimalRange, APointLikeAnimalRangeIsCoveredWhollyOrNotAtAll) {
  EXPECT_DOUBLE_EQ(range_shortfall({37, 47}, {40, 40}, 0.0).coverage, 1.0);
  EXPECT_DOUBLE_EQ(range_shortfall({41, 47}, {40, 40}, 0.0).coverage, 0.0);
}

TEST(AnimalRange, AShiftOfEveryAngleAndRangeLeavesTheShortfallAlone) {
  // Every convention shifts a joint by a fixed offset (CF + 90 deg in the cockroach's).
  const auto a = range_shortfall({0, 30}, {-5, 20}, 1.0), b = range_shortfall({90, 120}, {85, 110}, 1.0);
  EXPECT_DOUBLE_EQ(a.short_low, b.short_low);
  EXPECT_DOUBLE_EQ(a.short_high, b.short_high);
  EXPECT_DOUBLE_EQ(a.coverage, b.coverage);
}

TEST(AnimalRange, TheSweptRangeUsesTheWindowsFiniteSamplesOnly) {
  const auto t = times();
  std::vector<double> q;
  for (double x : t) q.push_back(triangle(x));
  q[5] = 100;   // t = 0.5 s: before the window
  q[40] = kNaN; // t = 4 s: a sample lost
  const auto s = swept_range(t, q, 1.0, 9.0);
  EXPECT_DOUBLE_EQ(s.range.min, 0.0);
  EXPECT_DOUBLE_EQ(s.range.max, 30.0);
  EXPECT_EQ(s.samples, 80);  // 81 samples from 1.0 to 9.0 s, one NaN
  EXPECT_EQ(swept_range(t, q, 20, 30).samples, 0);
  EXPECT_TRUE(std::isnan(swept_range(t, q, 20, 30).range.min));
}

TEST(AnimalRange, TheTableCountsTheJointsShortOfTheAnimalRange) {
  const auto t = times();
  std::vector<double> q, q_des, flat(t.size(), kNaN);
  for (double x : t) {
    q.push_back(triangle(x));
    q_des.push_back(triangle(x) + 2);
  }
  const std::vector<JointAngles> joints{{"RF.cf", &q_des, &q, {-5, 20}, {-20, 30}},
                                        {"RF.ft", &q_des, &q, {5, 25}, {-30, 45}},
                                        {"RM.cf", &q_des, &flat, {0, 10}, {kNaN, kNaN}}};
  const auto rows = animal_range_table(t, joints, 1.0, 9.0, 1.0);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].joint, "RF.cf");
  EXPECT_DOUBLE_EQ(rows[0].shortfall.short_low, 5.0);
  EXPECT_DOUBLE_EQ(rows[0].shortfall.short_high, 0.0);
  EXPECT_DOUBLE_EQ(rows[0].commanded.min, 2.0);
  EXPECT_DOUBLE_EQ(rows[0].commanded.max, 32.0);
  EXPECT_DOUBLE_EQ(rows[0].reference.max, 30.0);
  EXPECT_FALSE(rows[1].shortfall.short_of);  // 0..30 covers 5..25
  EXPECT_EQ(rows[2].samples, 0);
  EXPECT_FALSE(rows[2].shortfall.short_of);  // nothing measured: not counted
  EXPECT_TRUE(std::isnan(rows[2].shortfall.coverage));
  EXPECT_EQ(joints_short(rows), 1);
}

// --- the walking task's writer, on a synthetic trace ------------------------------------------

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/blaberus-animal-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
};

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::vector<std::map<std::string, std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto cells = split(line, ',');
    std::map<std::string, std::string> r;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) r[header[i]] = cells[i];
    rows.push_back(r);
  }
  return rows;
}

TEST(AnimalComparison, ARunsTableAndFiguresInTheCockroachConvention) {
  TempDir dir;
  // A synthetic digitised history (cockroach convention: RF.cf = engine + 90 deg).
  write(dir.path / "animal.csv", "# synthetic\nt_s,RF.cf\n0,130\n0.5,150\n1.0,130\n");
  const auto loaded = dsl::load_scenario(test::source_dir() / "scenarios/air_walking_tripod.yaml",
                                         {{"output.animal_comparison", "{rom: animal, convention: cockroach, legs: [RF, LF], animal_csv: " +
                                                                           (dir.path / "animal.csv").string() + "}"}});
  const auto model = model::compile_model(loaded.scenario.robot, "", &loaded.sources);
  tasks::validate_animal_comparison(loaded, model);
  // Every RF and LF joint at rest, except RF.cf sweeping 0..30 deg (engine) and LF.cf its mirror.
  WalkingTrace tr;
  tr.t = times();
  for (const char* leg : {"RF", "LF"})
    for (const char* j : {"gamma", "beta", "alpha", "cf", "ft"}) {
      tr.joint_names.push_back(std::string(leg) + "." + j);
      const double sign = std::string(leg) == "LF" ? -1.0 : 1.0;
      std::vector<double> q;
      for (double x : tr.t) q.push_back(std::string(j) == "cf" ? sign * triangle(x) * kRad : -0.5);
      tr.q.push_back(q);
      tr.q_des.push_back(q);
    }
  const auto out = tasks::write_animal_comparison(loaded, model, tr, 1.0, 9.0, dir.path, dir.path / "figures", plot::Formats{});
  const auto rows = read_csv(dir.path / "animal_range.csv");
  ASSERT_EQ(rows.size(), 10u);
  for (const auto& r : rows) {
    if (r.at("joint") != "RF.cf" && r.at("joint") != "LF.cf") continue;
    EXPECT_EQ(r.at("convention"), "cockroach");
    // Table 13's RF CF 30..70 deg is 120..160 deg in the cockroach's convention; the joint's
    // 0..30 deg is 90..120: it reaches none of the animal range and stops 40 deg short of its top.
    const double sign = r.at("joint") == "LF.cf" ? -1.0 : 1.0;
    EXPECT_NEAR(std::stod(r.at("measured_" + std::string(sign > 0 ? "min" : "max") + "_deg")), sign * 90.0, 1e-9) << r.at("joint");
    EXPECT_NEAR(std::stod(r.at("animal_" + std::string(sign > 0 ? "max" : "min") + "_deg")), sign * 160.0, 1e-9) << r.at("joint");
    EXPECT_NEAR(std::stod(r.at("short_high_deg")) + std::stod(r.at("short_low_deg")), 40.0, 1e-9) << r.at("joint");
    EXPECT_NEAR(std::stod(r.at("coverage")), 0.0, 1e-12);
    EXPECT_EQ(r.at("short"), "1");
  }
  EXPECT_EQ(out.metrics.front().name, "joints short of the animal range");
  EXPECT_EQ(out.metrics.front().value, static_cast<double>(joints_short(out.rows)));
  EXPECT_GE(out.metrics.front().value, 2.0);  // at least both CF joints
  for (const auto& m : out.metrics)
    if (m.name == "RF.cf short of the animal range") EXPECT_NEAR(m.value, 40.0, 1e-9);
  EXPECT_EQ(out.json["convention"], "cockroach");
  EXPECT_TRUE(fs::exists(dir.path / "figures/animal_range.png"));
  EXPECT_TRUE(fs::exists(dir.path / "figures/animal_range_RF_cf.png"));
  EXPECT_TRUE(fs::exists(dir.path / "figures/animal_range_LF_ft.png"));
}

TEST(AnimalComparison, UnknownRomSetsConventionsAndLegsAreRefusedAtTheirKeys) {
  const auto file = test::source_dir() / "scenarios/air_walking_tripod.yaml";
  const auto loaded = dsl::load_scenario(file, {{"output.animal_comparison", "{rom: animl, convention: insect, legs: [RF, XX]}"}});
  const auto model = model::compile_model(loaded.scenario.robot, "", &loaded.sources);
  try {
    tasks::validate_animal_comparison(loaded, model);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const char* w : {"output.animal_comparison.rom", "no ROM set 'animl'", "animal", "output.animal_comparison.convention",
                          "no angle convention 'insect'", "output.animal_comparison.legs", "no leg named 'XX'"})
      EXPECT_NE(what.find(w), std::string::npos) << w << " in:\n" << what;
  }
}

// --- the animal history reader ---------------------------------------------------------------

const std::vector<std::string> kJoints{"RF.gamma", "RF.beta", "RF.cf", "RM.cf"};

TEST(AnimalHistoryCsv, ReadsCommentsTimesAndAnyJoints) {
  TempDir dir;
  write(dir.path / "a.csv", "# synthetic, not animal data\r\n\nt_s, RF.cf ,RM.cf\r\n0.0,40,20\n0.1,45.5,21\n\n0.2,50,22.25\n");
  const auto h = read_animal_history_csv(dir.path / "a.csv", kJoints);
  EXPECT_EQ(h.t, (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_EQ(h.angles.at("RF.cf"), (std::vector<double>{40, 45.5, 50}));
  EXPECT_EQ(h.angles.at("RM.cf"), (std::vector<double>{20, 21, 22.25}));
  EXPECT_EQ(h.angles.size(), 2u);
}

struct BadCsv {
  const char* name;
  std::string text;
  int line, column;
  std::string expect;
};

TEST(AnimalHistoryCsv, EveryBadFileIsRefusedAtItsLineAndColumn) {
  const std::vector<BadCsv> cases = {
      {"no time column", "RF.cf,t_s\n0,1\n", 1, 1, "not the time t_s"},
      {"header only time", "# c\nt_s\n0\n1\n", 2, 1, "names no joint"},
      {"unknown joint", "t_s,RF.cf,RF.cff\n0,1,2\n", 1, 11, "did you mean 'RF.cf'?"},
      {"twice", "t_s,RF.cf,RF.cf\n0,1,2\n", 1, 11, "second column"},
      {"ragged", "t_s,RF.cf\n0,1\n0.1\n", 3, 1, "1 cells where the header has 2"},
      {"not a number", "t_s,RF.cf\n0,1\n0.1, 4x\n", 3, 6, "'4x' is not a finite number"},
      {"nan", "t_s,RF.cf\n0,nan\n", 2, 3, "not a finite number"},
      {"time back", "t_s,RF.cf\n0,1\n0.2,2\n0.1,3\n", 4, 1, "does not increase"},
      {"degrees", "t_s,RF.cf\n0,1\n0.1,700\n", 3, 5, "more than a turn"},
      {"one row", "t_s,RF.cf\n0,1\n", 2, 1, "1 row of angles"},
      {"empty", "", 0, 0, "has no header"},
      {"nul", std::string("t_s,RF.cf\n0,\0\n", 14), 2, 1, "NUL bytes"},
  };
  TempDir dir;
  for (const auto& c : cases) {
    const fs::path f = dir.path / "bad.csv";
    write(f, c.text);
    try {
      (void)read_animal_history_csv(f, kJoints);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      ASSERT_FALSE(e.diagnostics().empty());
      const auto& d = e.diagnostics().front();
      EXPECT_EQ(d.loc.file, f.string()) << c.name;
      EXPECT_EQ(d.loc.line, c.line) << c.name << ": " << e.what();
      EXPECT_EQ(d.loc.column, c.column) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << c.name << ": " << e.what();
    }
  }
  EXPECT_THROW((void)read_animal_history_csv(dir.path / "missing.csv", kJoints), InputError);
}

}  // namespace
}  // namespace blaberus
