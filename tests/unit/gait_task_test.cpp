// The gait pipeline of a scenario: the workspace check before a run (errors naming the leg and
// point, warnings inside the margin), no foot target outside the workspace during a Cruse run
// through IK on the kinematic plant, and the CLI run writing its outputs.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "assemble/controller_run.h"
#include "record/signal_scheme.h"
#include "tasks/task.h"
#include "test_support.h"

namespace blaberus {
namespace {

dsl::LoadedScenario scenario(const std::string& file, const std::vector<std::string>& sets = {}) {
  std::vector<dsl::Override> o;
  for (const auto& s : sets) o.push_back(dsl::parse_override(s));
  return dsl::load_scenario(test::source_dir() / "scenarios" / file, o);
}

TEST(GaitPlan, APathOutsideTheWorkspaceIsAnErrorNamingLegAndPoint) {
  const auto l = scenario("gait_tripod.yaml", {"gait.rear.aep=-4 in"});
  try {
    tasks::compile_and_validate(l);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("gait.rear"), std::string::npos) << msg;
    EXPECT_NE(msg.find("leg RR: point"), std::string::npos) << msg;
    EXPECT_NE(msg.find("beyond the workspace margin"), std::string::npos) << msg;
  }
}

TEST(GaitPlan, SeedPathsFitWithinTheMarginAndWarningsStayInsideIt) {
  const auto l = scenario("gait_cruse.yaml");
  const auto m = tasks::compile_and_validate(l);
  const auto plan = assemble::plan_gait(l, m);
  ASSERT_EQ(plan.paths.size(), 6u);
  for (const auto& w : plan.report.warnings) {
    EXPECT_EQ(w.result.reach, gait::Reach::InMargin) << w.str();
    EXPECT_LE(w.result.excess, l.scenario.gait.workspace_margin.si + 1e-9) << w.str();
  }
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_LE(plan.pep_ranges[i].lo, plan.paths[i].pep);
    EXPECT_LE(plan.pep_ranges[i].hi, plan.paths[i].aep - l.scenario.gait.cruse.min_stroke.si + 1e-12);
  }
}

TEST(GaitSim, NoFootTargetLeavesTheWorkspaceDuringACruseRun) {
  const auto l = scenario("gait_cruse.yaml", {"ik.method=mmp", "gait.duration=8 s", "gait.control_rate=200 Hz",
                                              "gait.log_rate=50 Hz", "gait.cruse.magnitudes.m1=-2 in"});
  const auto m = tasks::compile_and_validate(l);
  const auto plan = assemble::plan_gait(l, m);
  record::SignalRegistry registry;
  assemble::ControllerRun run(l, m, plan, registry, {.log_decimation = 4, .keep = {"leg.*.target.*"}});
  const auto r = run.run({.duration = 8.0, .duration_key = "gait.duration"});
  ASSERT_TRUE(r.ok()) << r.summary();
  const auto* cruse = run.controller().cruse();
  ASSERT_NE(cruse, nullptr);
  std::int64_t clamps = 0;
  for (int leg = 0; leg < 6; ++leg) clamps += cruse->clamp_count(leg);
  EXPECT_GT(clamps, 0);  // the doubled mechanism 1 pushes PEP targets into their limits
  for (std::size_t leg = 0; leg < 6; ++leg) {
    const gait::WorkspaceCheck ws(m.legs[leg], l.scenario.gait.workspace_margin.si);
    const auto& name = m.legs[leg].name;
    const auto* x = run.memory().find(record::leg_signal(name, "target.x"));
    const auto* y = run.memory().find(record::leg_signal(name, "target.y"));
    const auto* z = run.memory().find(record::leg_signal(name, "target.z"));
    ASSERT_TRUE(x && y && z);
    ASSERT_EQ(x->size(), 8u * 50u);
    for (std::size_t k = 0; k < x->size(); ++k)
      ASSERT_NE(ws.check(Eigen::Vector3d(x->v[k], y->v[k], z->v[k])).reach, gait::Reach::Beyond) << name << " at t=" << (*x->t)[k];
  }
  EXPECT_EQ(run.controller().ik_off_target(), 0);
}

TEST(GaitCli, RunWritesMetricsFiguresAndEvents) {
  const auto out = test::fresh_temp_dir("gait-cli");
  const auto res = test::run_cli("run scenarios/gait_tripod.yaml --output-root '" + out.string() + "'");
  ASSERT_EQ(res.exit_code, 0) << res.output;
  std::filesystem::path run;
  for (const auto& e : std::filesystem::directory_iterator(out)) run = e.path();
  ASSERT_FALSE(run.empty());
  for (const char* f : {"metrics.json", "report.md", "gait_events.csv", "signals.csv", "figures/footfall.png", "figures/foot_paths.png", "figures/pep_targets.png"})
    EXPECT_TRUE(std::filesystem::exists(run / f)) << f;
  std::ifstream in(run / "metrics.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["RF period"]["value"].get<double>(), 1.2, 1e-6);
  EXPECT_EQ(j["tripod settled"]["value"].get<double>(), 1.0);
  std::filesystem::remove_all(out);
}

TEST(GaitCli, ARenderBlockDrawsTheGaitsMotion) {
  const auto out = test::fresh_temp_dir("gait-render");
  const auto res = test::run_cli("run scenarios/gait_tripod.yaml --set gait.duration=1.2s --set \"render={at: [0.6 s], views: [iso, side]}\" "
                                 "--out '" + out.string() + "'");
  ASSERT_EQ(res.exit_code, 0) << res.output;
  EXPECT_TRUE(std::filesystem::exists(out / "snapshots/iso_0.600s.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "snapshots/side_0.600s.png"));
  std::ifstream in(out / "manifest.json");
  EXPECT_EQ(nlohmann::json::parse(in)["snapshots"]["frames"].size(), 2u);
  const auto late = test::run_cli("validate scenarios/gait_tripod.yaml --set gait.duration=1.2s --set 'render={at: [2 s]}'");
  EXPECT_EQ(late.exit_code, 2) << late.output;
  EXPECT_NE(late.output.find("render.at"), std::string::npos) << late.output;
  std::filesystem::remove_all(out);
}

TEST(GaitCli, ABackendOtherThanKinematicIsRefusedNotIgnored) {
  const auto dir = test::fresh_temp_dir("gait-bullet");
  const auto res = test::run_cli("run scenarios/gait_tripod.yaml --set backend=bullet --out '" + dir.string() + "'");
  EXPECT_EQ(res.exit_code, 2) << res.output;
  EXPECT_NE(res.output.find("'backend': the gait task runs on the kinematic plant"), std::string::npos) << res.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "manifest.json"));
}

TEST(GaitCli, MalformedGaitInputExitsTwoNamingTheKey) {
  const auto phases = test::run_cli("validate scenarios/gait_cruse.yaml --set 'gait.cruse.initial_phases=[0.1, 0.2]'");
  EXPECT_EQ(phases.exit_code, 2) << phases.output;
  EXPECT_NE(phases.output.find("gait.cruse.initial_phases"), std::string::npos) << phases.output;
  EXPECT_NE(phases.output.find("2 phases given for 6 legs"), std::string::npos) << phases.output;
  const auto tripod_speed = test::run_cli("validate scenarios/gait_tripod.yaml --set 'gait.timeline=[{at: 1 s, speed: 5 in/s}]'");
  EXPECT_EQ(tripod_speed.exit_code, 2) << tripod_speed.output;
  EXPECT_NE(tripod_speed.output.find("gait.timeline[0].speed"), std::string::npos) << tripod_speed.output;
  const auto units = test::run_cli("validate scenarios/gait_cruse.yaml --set 'gait.speed=5 deg'");
  EXPECT_EQ(units.exit_code, 2) << units.output;
  EXPECT_NE(units.output.find("gait.speed"), std::string::npos) << units.output;
}

}  // namespace
}  // namespace blaberus
