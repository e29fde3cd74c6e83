// The three pneumatic scenarios run end to end and write what a researcher reads.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace blaberus {
namespace {

namespace fs = std::filesystem;

nlohmann::json run_scenario(const std::string& name, const std::string& extra = "") {
  const auto out = test::fresh_temp_dir(name);
  const auto r = test::run_cli("run scenarios/" + name + ".yaml --quiet --out '" + out.string() + "' " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"metrics.json", "report.md", "manifest.json"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::is_empty(out / "figures"));
  std::ifstream in(out / "metrics.json");
  auto j = nlohmann::json::parse(in);
  fs::remove_all(out);
  return j;
}

double value(const nlohmann::json& m, const std::string& key) {
  EXPECT_TRUE(m.contains(key)) << key;
  return m.contains(key) && m[key]["value"].is_number() ? m[key]["value"].get<double>() : NAN;
}

TEST(PneumaticScenarios, TestRigShortensMoreAtHigherPressure) {
  const auto m = run_scenario("actuator_test_rig");
  double last = 1e9;
  for (const char* p : {"30 psi", "50 psi", "70 psi", "90 psi"}) {
    const double l = value(m, std::string("final length at ") + p);
    EXPECT_LT(l, last) << p;
    EXPECT_GT(l, 300 * 0.74) << p;  // never beyond the stroke
    last = l;
  }
}

TEST(PneumaticScenarios, ForceMapReportsBothErrorsOfBothModels) {
  const auto m = run_scenario("muscle_force_map");
  EXPECT_LT(value(m, "sarosi RMSE, leave-one-pressure-out"), value(m, "tondu_lopez RMSE, leave-one-pressure-out"));
  EXPECT_GE(value(m, "sarosi RMSE, leave-one-pressure-out"), value(m, "sarosi RMSE, refitted (in-sample)"));
}

TEST(PneumaticScenarios, JointStepTracksAndTheReflexCutsTheDelay) {
  const auto m = run_scenario("joint_step");
  EXPECT_LT(std::abs(value(m, "final error, with reflex")), 2.0);
  EXPECT_LT(std::abs(value(m, "final error, without reflex")), 2.0);
  EXPECT_LT(value(m, "delay to 10 % of the step, with reflex"), value(m, "delay to 10 % of the step, without reflex"));
  EXPECT_EQ(value(m, "interlock conflicts, with reflex"), 0.0);
}

// From a vented start every muscle begins pushed shorter than it is free and buckles: the reflex
// must cut the time the RF lines spend buckled (figures 83-86's cause). 3 s of a tensioning_reflex
// scenario, one run per case, at the robot file's collapse force: the worst RF line's buckled
// time [%] without and with the reflex.
std::pair<double, double> buckled_from_vented_start(const std::string& scenario) {
  const auto m = run_scenario(scenario, "--set walking.duration=3s --set 'tensioning_reflex.collapse_scales=[1]' --set tensioning_reflex.members=1 "
                                        "--set walking.initial.precharge=none");
  return {value(m, "RF time buckled, worst line, without the reflex, collapse x1"), value(m, "RF time buckled, worst line, with the reflex, collapse x1")};
}

TEST(PneumaticScenarios, TensioningReflexCutsTheTimeTheRFMusclesSpendBuckled) {
  const auto [without, with] = buckled_from_vented_start("tensioning_reflex");
  EXPECT_GT(without, 5.0);
  EXPECT_LT(with, 0.6 * without);
}

TEST(PneumaticScenarios, TensioningReflexOnTheSeedsRobotCutsTheBuckledTimeToo) {
  const auto [without, with] = buckled_from_vented_start("seed_tensioning_reflex");
  EXPECT_GT(without, 5.0);
  EXPECT_LT(with, 0.6 * without);
}

// Figures 83-86 on the seed's robot (its P control, switching valves, the measured muscle), both
// runs from the start pose's precharge, at the robot file's collapse force, 8 s: over an ensemble
// the reflex cuts the mean error of every RF joint and of the RF foot, as the seed has it. 16
// members, not the shipped 8: CF's ratio is 0.996 +- 0.004 with 8, 0.993 +- 0.003 with 16. Under
// eq. 40 (a muscle taut at any pressure) every ratio is 1. With reflex_gain 0 only the buckled
// check fails (two thirds remain): holding the outlets shut below the minimum already cuts errors.
TEST(PneumaticScenarios, TensioningReflexCutsEveryRFErrorOnTheSeedsRobot) {
  const auto m = run_scenario("seed_tensioning_reflex", "--set 'tensioning_reflex.collapse_scales=[1]' --set tensioning_reflex.members=16");
  EXPECT_EQ(value(m, "RF joints whose error shrinks with the reflex, collapse x1"), 5.0);
  EXPECT_LT(value(m, "RF foot error with / without the reflex, collapse x1"), 0.98);
  EXPECT_LT(value(m, "RF time buckled, worst line, with the reflex, collapse x1"),
            0.5 * value(m, "RF time buckled, worst line, without the reflex, collapse x1"));
}

TEST(PneumaticScenarios, SwitchingValvesRunTheJointStepToo) {
  const auto m = run_scenario("joint_step", "--set pneumatics.valve_model=switching --set pneumatics.substep=0.1ms");
  EXPECT_LT(std::abs(value(m, "final error, with reflex")), 2.0);
}

}  // namespace
}  // namespace blaberus
