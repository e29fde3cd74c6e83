#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <thread>

#include "common/errors.h"
#include "common/version.h"
#include "record/run_folder.h"
#include "record_test_util.h"

using namespace blaberus;
using namespace blaberus::record;
using blaberus::record::testing::slurp;
using blaberus::record::testing::spit;
using blaberus::record::testing::TempDir;
namespace fs = std::filesystem;

namespace {

// 2024-05-01T12:34:56.789Z
const RunFolder::Clock::time_point kWhen =
    RunFolder::Clock::time_point(std::chrono::milliseconds(1714566896789LL));

RunFolder::IdSource sequence(std::vector<std::uint32_t> ids) {
  auto state = std::make_shared<std::pair<std::vector<std::uint32_t>, std::size_t>>(std::move(ids), 0);
  return [state] {
    auto& [v, i] = *state;
    return v[std::min(i++, v.size() - 1)];
  };
}

nlohmann::json manifest_on_disk(const RunFolder& run) { return nlohmann::json::parse(slurp(run.dir() / "manifest.json")); }

}  // namespace

TEST(RecordRunFolder, TimestampsAreUtc) {
  EXPECT_EQ(utc_compact(kWhen), "20240501T123456Z");
  EXPECT_EQ(utc_iso(kWhen), "2024-05-01T12:34:56.789Z");
}

TEST(RecordRunFolder, NewFolderIsNamedScenarioTimestampAndId) {
  TempDir root;
  const auto run = RunFolder::create_new(root / "output", "tripod_flat", kWhen, sequence({0xabcd}));
  EXPECT_EQ(run.name(), "tripod_flat-20240501T123456Z-00abcd");
  EXPECT_EQ(run.dir(), root / "output" / "tripod_flat-20240501T123456Z-00abcd");
  EXPECT_TRUE(fs::is_directory(run.dir()));

  const auto real = RunFolder::create_new(root / "output", "tripod_flat");
  EXPECT_TRUE(std::regex_match(real.name(), std::regex(R"(tripod_flat-\d{8}T\d{6}Z-[0-9a-f]{6})"))) << real.name();
}

TEST(RecordRunFolder, TakenNameIsRetriedWithANewId) {
  TempDir root;
  fs::create_directories(root / "tripod-20240501T123456Z-000001");
  spit(root / "tripod-20240501T123456Z-000001" / "mine.txt", "another run's data");
  const auto run = RunFolder::create_new(root.path(), "tripod", kWhen, sequence({1, 1, 2}));
  EXPECT_EQ(run.name(), "tripod-20240501T123456Z-000002");
  EXPECT_EQ(slurp(root / "tripod-20240501T123456Z-000001" / "mine.txt"), "another run's data");
  EXPECT_FALSE(fs::exists(root / "tripod-20240501T123456Z-000001" / "manifest.json"));
}

TEST(RecordRunFolder, GivesUpWithRunErrorWhenEveryIdIsTaken) {
  TempDir root;
  fs::create_directories(root / "tripod-20240501T123456Z-000001");
  EXPECT_THROW(RunFolder::create_new(root.path(), "tripod", kWhen, sequence({1})), RunError);
}

TEST(RecordRunFolder, ConcurrentRunsNeverShareAFolder) {
  TempDir root;
  constexpr int kRuns = 8;
  std::vector<std::string> names(kRuns);
  std::vector<std::thread> threads;
  for (int k = 0; k < kRuns; ++k)
    threads.emplace_back([&, k] {
      // Every run tries the ids 0, 1, 2, ... in the same order: they collide on purpose.
      auto ids = [n = 0u]() mutable { return n++; };
      names[k] = RunFolder::create_new(root.path(), "s", kWhen, ids).name();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), std::size_t(kRuns));
}

TEST(RecordRunFolder, ScenarioNameIsMadePathSafe) {
  TempDir root;
  const auto run = RunFolder::create_new(root.path(), "../robots/x y", kWhen, sequence({7}));
  EXPECT_EQ(run.name(), "_robots_x_y-20240501T123456Z-000007");
  EXPECT_EQ(run.dir().parent_path(), root.path());
}

TEST(RecordRunFolder, ExactFolderIsCreatedWithParentsOrAcceptedWhenEmpty) {
  TempDir root;
  const auto run = RunFolder::create_exact(root / "a" / "b" / "mine");
  EXPECT_TRUE(fs::exists(root / "a" / "b" / "mine" / "manifest.json"));
  EXPECT_EQ(run.name(), "mine");
  fs::create_directories(root / "empty");
  EXPECT_EQ(RunFolder::create_exact(root.path().string() + "/empty/").name(), "empty");
}

TEST(RecordRunFolder, ExactFolderRefusesToOverwrite) {
  TempDir root;
  fs::create_directories(root / "used");
  spit(root / "used" / "signals.csv", "keep me");
  try {
    RunFolder::create_exact(root / "used");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not empty"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find((root / "used").string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(root / "used" / "signals.csv"), "keep me");
  spit(root / "file", "x");
  EXPECT_THROW(RunFolder::create_exact(root / "file"), InputError);
}

TEST(RecordRunFolder, ManifestStartsRunningWithEngineFieldsThenCallerFields) {
  TempDir root;
  auto run = RunFolder::create_new(root.path(), "tripod", kWhen, sequence({1}));
  auto m = manifest_on_disk(run);
  EXPECT_EQ(m["status"], "running");
  EXPECT_EQ(m["run"], run.name());
  EXPECT_EQ(m["engine_version"], kEngineVersion);
  EXPECT_EQ(m["git_hash"], kGitHash);
  EXPECT_EQ(m["start_time"], "2024-05-01T12:34:56.789Z");
  EXPECT_TRUE(m["end_time"].is_null());
  EXPECT_FALSE(m.contains("error"));

  run.set_fields({{"scenario", {{"gait", {{"kind", "tripod"}}}}}, {"seed", 42}});  // not alphabetical
  run.set_field("model_fingerprint", "0123456789abcdef");
  m = manifest_on_disk(run);
  EXPECT_EQ(m["scenario"]["gait"]["kind"], "tripod");
  EXPECT_EQ(m["seed"], 42);
  EXPECT_EQ(m["model_fingerprint"], "0123456789abcdef");
  EXPECT_EQ(m["status"], "running");
  // Engine fields come first so a person opening the file sees the status at once; caller
  // fields follow in the order given.
  std::vector<std::string> keys;
  for (const auto& [k, v] : run.manifest().items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"run", "status", "engine_version", "git_hash", "start_time", "end_time",
                                            "scenario", "seed", "model_fingerprint"}));
  EXPECT_FALSE(fs::exists(run.dir() / "manifest.json.partial"));
}

TEST(RecordRunFolder, EveryStatusChangeRewritesTheManifest) {
  TempDir root;
  auto run = RunFolder::create_new(root.path(), "s", kWhen, sequence({1}));
  run.set_field("seed", 7);
  run.fail("valve board not responding");
  auto m = manifest_on_disk(run);
  EXPECT_EQ(run.status(), RunStatus::Failed);
  EXPECT_EQ(m["status"], "failed");
  EXPECT_EQ(m["error"], "valve board not responding");
  EXPECT_TRUE(std::regex_match(m["end_time"].get<std::string>(),
                               std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)")));
  EXPECT_EQ(m["seed"], 7);

  run.interrupt();
  m = manifest_on_disk(run);
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_FALSE(m.contains("error"));
  run.complete();
  EXPECT_EQ(manifest_on_disk(run)["status"], "complete");
}

TEST(RecordRunFolder, EngineFieldsCannotBeOverwrittenByTheCaller) {
  TempDir root;
  auto run = RunFolder::create_new(root.path(), "s", kWhen, sequence({1}));
  EXPECT_THROW(run.set_field("status", "complete"), std::invalid_argument);
  EXPECT_THROW(run.set_fields({{"seed", 1}, {"git_hash", "x"}}), std::invalid_argument);
  EXPECT_FALSE(manifest_on_disk(run).contains("seed"));  // rejected as a whole
  EXPECT_THROW(run.set_fields(nlohmann::json::array()), std::invalid_argument);
}

TEST(RecordRunFolder, SubfoldersAreCreatedOnDemand) {
  TempDir root;
  const auto run = RunFolder::create_new(root.path(), "s", kWhen, sequence({1}));
  EXPECT_FALSE(fs::exists(run.dir() / "figures"));
  EXPECT_FALSE(fs::exists(run.dir() / "snapshots"));
  EXPECT_EQ(run.figures_dir(), run.dir() / "figures");
  EXPECT_TRUE(fs::is_directory(run.dir() / "figures"));
  EXPECT_TRUE(fs::is_directory(run.snapshots_dir()));
  EXPECT_EQ(run.file("signals.csv"), run.dir() / "signals.csv");
}

TEST(RecordRunFolder, WritesMetricsAndReportFiles) {
  TempDir root;
  auto run = RunFolder::create_new(root.path(), "s", kWhen, sequence({1}));
  run.write_metrics({{"forward speed", 0.31, "m/s", "0.3"}, {"duty factor", 0.5, "1", ""}});
  const auto metrics = nlohmann::json::parse(slurp(run.dir() / "metrics.json"));
  EXPECT_EQ(metrics["forward speed"]["value"], 0.31);
  EXPECT_EQ(metrics["forward speed"]["unit"], "m/s");
  EXPECT_EQ(metrics["forward speed"]["seed"], "0.3");
  EXPECT_FALSE(metrics["duty factor"].contains("seed"));
  Report rep;
  rep.title = "Tripod on flat ground";
  rep.facts = {{"gait", "tripod"}};
  rep.metrics = {{"forward speed", 0.31, "m/s", ""}};
  rep.figures = {"figures/q.png"};
  run.write_report(rep);
  std::string md = slurp(run.dir() / "report.md");
  EXPECT_EQ(md.rfind("# Tripod on flat ground\n", 0), 0u);
  EXPECT_NE(md.find("![q](figures/q.png)"), std::string::npos);
  // What the manifest knows comes first in the Run list: the scenario and every --set.
  run.set_fields({{"scenario_file", "scenarios/x.yaml"}, {"overrides", {"a.b=1", "c=2 in"}}});
  run.write_report(rep);
  md = slurp(run.dir() / "report.md");
  EXPECT_NE(md.find("## Run\n\n- scenario: `scenarios/x.yaml`\n- overrides: `--set a.b=1`, `--set c=2 in`\n- gait: tripod\n"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(run.dir() / "report.md.partial"));
}
