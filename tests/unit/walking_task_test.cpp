// The walking task end to end through the CLI: short air, ground and standing runs on Bullet
// with the whole chain (gait -> NN IK -> PD -> valves -> muscles), the same controller on the
// kinematic plant, bit-identical signals from the same scenario, and bad input refused (exit 2).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.h"

namespace blaberus {
namespace {

nlohmann::json run_metrics(const std::string& name, const std::string& scenario, const std::string& sets, std::string* signals = nullptr) {
  const auto dir = test::fresh_temp_dir(name);
  const auto r = test::run_cli("run " + scenario + " " + sets + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "walking_metrics.json");
  EXPECT_TRUE(in.good()) << r.output;
  nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  if (signals) {
    std::ifstream s(dir / "signals.csv");
    std::stringstream ss;
    ss << s.rdbuf();
    *signals = ss.str();
  }
  std::filesystem::remove_all(dir);
  return m;
}

TEST(WalkingTask, AirWalkingFollowsTheTrajectoriesWithoutTouchingTheGround) {
  const auto m = run_metrics("air", "scenarios/air_walking_tripod.yaml", "--set walking.duration=3.6s --set walking.settle=1.2s --set render.at=[1s]");
  ASSERT_TRUE(m.is_object());
  EXPECT_EQ(m["run"]["status"], "completed");
  double worst_mean = 0;
  for (const auto& [name, j] : m["joints"].items()) worst_mean = std::max(worst_mean, j["mean_abs_deg"].get<double>());
  EXPECT_LT(worst_mean, 10.0) << "every joint follows its desired angle on average within 10 deg";
  EXPECT_EQ(m["contacts"]["total"], 0);
  EXPECT_NEAR(m["body_motion"]["peak_to_peak_in"].get<double>(), 0.0, 1e-9) << "the body is held";
}

TEST(WalkingTask, GroundWalkingMovesForwardWithoutFalling) {
  std::string a, b;
  const auto m = run_metrics("ground", "scenarios/ground_walking_tripod.yaml", "--set walking.duration=4.8s", &a);
  ASSERT_TRUE(m.is_object());
  EXPECT_EQ(m["run"]["status"], "completed");
  EXPECT_FALSE(m["stability"]["fell"].get<bool>());
  EXPECT_GT(m["forward_velocity"]["in_per_s"].get<double>(), 2.0);
  EXPECT_LT(m["stability"]["max_abs_roll_deg"].get<double>(), 30.0);
  // Determinism: the same scenario gives the same signals, bit for bit.
  (void)run_metrics("ground2", "scenarios/ground_walking_tripod.yaml", "--set walking.duration=4.8s", &b);
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

TEST(WalkingTask, StandingHoldsTheRobotUp) {
  const auto m = run_metrics("stand", "scenarios/standing.yaml", "--set walking.duration=2s --set walking.settle=0.5s");
  ASSERT_TRUE(m.is_object());
  EXPECT_FALSE(m["stability"]["fell"].get<bool>());
  EXPECT_GT(m["stability"]["min_body_height_in"].get<double>(), 4.0);
}

TEST(WalkingTask, TheSameControllerDrivesTheKinematicPlant) {
  const auto m = run_metrics("kin", "scenarios/air_walking_tripod.yaml",
                             "--set backend=kinematic --set walking.duration=2.4s --set walking.settle=1.2s --set render.at=[1s]");
  ASSERT_TRUE(m.is_object());
  for (const auto& [name, j] : m["joints"].items()) EXPECT_LT(j["max_abs_deg"].get<double>(), 3.0) << name;
}

TEST(WalkingTask, AFaultedRunFailsExitsOneAndDrawsNothingPastTheFault) {
  const auto dir = test::fresh_temp_dir("fault");
  // A divergence guard below what the legs reach as the robot drops at the start: the run stops at
  // 0.014 s; a snapshot is asked for before it and at 3 s.
  const auto r = test::run_cli("run scenarios/ground_walking_tripod.yaml --set \"dynamics.divergence.max_joint_velocity=7 rad/s\" "
                               "--set walking.duration=3.5s --set \"render.at=[0.005 s, 3 s]\" --out " + dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("run failed: the run stopped on a fault (t=0.014 s: the simulation diverged: joint RR.cf"), std::string::npos)
      << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "snapshots/iso_0.005s.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "snapshots/iso_3.000s.png")) << "no frame past the fault";
  for (const auto& f : std::filesystem::recursive_directory_iterator(dir))
    EXPECT_NE(f.path().extension(), ".partial") << f.path();
  std::ifstream report(dir / "report.md");
  std::stringstream rs;
  rs << report.rdbuf();
  EXPECT_NE(rs.str().find("Snapshots not drawn at 3 s"), std::string::npos) << rs.str();
  std::ifstream events(dir / "events.jsonl");
  ASSERT_TRUE(events.good()) << r.output;
  std::string line, fault_line;
  while (std::getline(events, line))
    if (line.find("\"kind\":\"fault\"") != std::string::npos) fault_line = line;
  ASSERT_FALSE(fault_line.empty()) << "no fault in events.jsonl";
  const auto ev = nlohmann::json::parse(fault_line);
  EXPECT_EQ(ev["fault"], "simulation");
  EXPECT_LT(ev["t"].get<double>(), 1.0);
  std::ifstream in(dir / "manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["status"], "failed");
  EXPECT_NE(manifest["error"].get<std::string>().find("diverged"), std::string::npos);
  EXPECT_EQ(manifest["snapshots"]["not_drawn_after_end_s"], nlohmann::json::array({3.0}));
  ASSERT_TRUE(manifest.contains("faults")) << manifest.dump(1);
  ASSERT_EQ(manifest["faults"].size(), 1u);
  EXPECT_EQ(manifest["faults"][0]["message"], ev["message"]);
  EXPECT_NE(manifest["faults"][0]["message"].get<std::string>().find("diverged"), std::string::npos);
  EXPECT_EQ(manifest["signals"]["rows_dropped"], 0) << "a simulation never drops a row";
  EXPECT_GT(manifest["signals"]["rows"].get<int>(), 0);
  std::filesystem::remove_all(dir);
}

TEST(WalkingTask, BadInputIsRefusedWithExitCode2) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--set backend=hardware", "backend"},
      {"--set dynamics.physics_step=0.3ms", "gait.control_rate"},
      {"--set walking.figure_leg=XX", "walking.figure_leg"},
      {"--set dynamics.terrain.kind=heightfield --set dynamics.terrain.file=missing.csv", "missing.csv"},
      {"--set walking.mode=ground --set backend=kinematic", "walking.mode"},
      {"--set dynamics.ground.model=spring_damper --set \"dynamics.ground.damping=-1 N*s/m\"", "dynamics.ground.damping"},
  };
  for (const auto& [sets, key] : cases) {
    const auto dir = test::fresh_temp_dir("bad");
    const auto r = test::run_cli("run scenarios/air_walking_tripod.yaml " + sets + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << sets << "\n" << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << sets << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "signals.csv")) << "nothing written for bad input";
    std::filesystem::remove_all(dir);
  }
}

}  // namespace
}  // namespace blaberus
