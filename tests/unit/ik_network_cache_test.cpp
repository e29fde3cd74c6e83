// The per-geometry IK network cache: the same key gives the same weights, a second use loads
// instead of training, the key follows geometry, ROM and training settings, two workers on one
// key train it once, and an entry that holds another key is refused.
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "common/errors.h"
#include "ik/network_cache.h"
#include "test_support.h"

namespace blaberus {
namespace {

constexpr double kIn = 0.0254;

// Small enough to train in a few seconds under the sanitizers, large enough to learn.
ik::LegTrainingSettings quick_settings() {
  ik::LegTrainingSettings s;
  s.box = {Eigen::Vector3d(-14, -11, -9) * kIn, Eigen::Vector3d(-10, -9, -6) * kIn, 1.0 * kIn};
  s.training.hidden = 6;
  s.training.max_iterations = 30;
  s.training.restarts = 1;
  return s;
}

std::size_t files_in(const std::filesystem::path& dir, const std::string& ext) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().extension() == ext;
  return n;
}

TEST(IkNetworkCache, SameKeyGivesTheSameWeightsAndASecondUseLoads) {
  const auto m = test::robot5();
  const auto& rr = m.leg("RR");
  const auto a = test::fresh_temp_dir("ikcache-a"), b = test::fresh_temp_dir("ikcache-b");
  const auto first = ik::cached_network(a, rr, m.rom_set, quick_settings());
  const auto elsewhere = ik::cached_network(b, rr, m.rom_set, quick_settings());
  EXPECT_TRUE(first.trained_now);
  EXPECT_TRUE(elsewhere.trained_now);
  EXPECT_EQ(first.key, elsewhere.key);
  EXPECT_EQ(first.weights.network.parameters(), elsewhere.weights.network.parameters());  // seeded: bit for bit

  const auto written = std::filesystem::last_write_time(first.file);
  int announced = 0;
  const auto again = ik::cached_network(a, rr, m.rom_set, quick_settings(), [&](const std::string&) { ++announced; });
  EXPECT_FALSE(again.trained_now);
  EXPECT_EQ(announced, 0);
  EXPECT_EQ(std::filesystem::last_write_time(first.file), written);
  EXPECT_EQ(again.weights.network.parameters(), first.weights.network.parameters());

  // What the cache hands out fits the leg it was trained for, and a left leg of the same type.
  EXPECT_NO_THROW(ik::check_fits(again.weights, m.leg("RR"), m, again.file.string()));
  EXPECT_NO_THROW(ik::check_fits(again.weights, m.leg("LR"), m, again.file.string()));
  EXPECT_TRUE(again.weights.network.parameters().allFinite());
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(IkNetworkCache, KeyFollowsGeometryRomAndTrainingSettings) {
  const auto m = test::robot5();
  const auto base = ik::cache_key(m.leg("RR"), quick_settings());
  EXPECT_EQ(base, ik::cache_key(m.leg("RR"), quick_settings()));
  const auto tibia = test::robot5("", {dsl::parse_override("robot.legs.rear.tibia=10in"),
                                       dsl::parse_override("robot.legs.rear.table_lengths=[1.75in, 5.5in, 7.74in, 10in]")});
  EXPECT_NE(base, ik::cache_key(tibia.leg("RR"), quick_settings()));
  EXPECT_NE(base, ik::cache_key(test::robot5("desired").leg("RR"), quick_settings()));
  auto seed = quick_settings();
  seed.training.seed = 2;
  EXPECT_NE(base, ik::cache_key(m.leg("RR"), seed));
  auto box = quick_settings();
  box.box.spacing = 0.5 * kIn;
  EXPECT_NE(base, ik::cache_key(m.leg("RR"), box));
  // A front-leg variant leaves the rear key alone: its networks stay shared.
  const auto coxa = test::robot5("", {{"robot.legs.front.coxa_inclination", "0deg"}});
  EXPECT_EQ(base, ik::cache_key(coxa.leg("RR"), quick_settings()));
  EXPECT_NE(ik::cache_key(m.leg("RF"), quick_settings()), ik::cache_key(coxa.leg("RF"), quick_settings()));
}

TEST(IkNetworkCache, TwoWorkersOnOneKeyTrainItOnce) {
  const auto m = test::robot5();
  const auto dir = test::fresh_temp_dir("ikcache-race");
  ik::CachedNetwork r1, r2;
  std::thread t1([&] { r1 = ik::cached_network(dir, m.leg("RR"), m.rom_set, quick_settings()); });
  std::thread t2([&] { r2 = ik::cached_network(dir, m.leg("RR"), m.rom_set, quick_settings()); });
  t1.join();
  t2.join();
  EXPECT_NE(r1.trained_now, r2.trained_now) << "exactly one worker trains";
  EXPECT_EQ(r1.weights.network.parameters(), r2.weights.network.parameters());
  EXPECT_EQ(files_in(dir, ".json"), 1u);
  EXPECT_EQ(files_in(dir, ".partial"), 0u);
  std::filesystem::remove_all(dir);
}

TEST(IkNetworkCache, AnEntryHoldingAnotherKeyIsRefused) {
  const auto m = test::robot5();
  const auto dir = test::fresh_temp_dir("ikcache-wrong");
  const auto made = ik::cached_network(dir, m.leg("RR"), m.rom_set, quick_settings());
  auto other = quick_settings();
  other.training.seed = 7;
  const auto wrong_name = dir / ("rear-" + ik::cache_key(m.leg("RR"), other) + ".json");
  std::filesystem::copy_file(made.file, wrong_name);
  try {
    ik::cached_network(dir, m.leg("RR"), m.rom_set, other);
    ADD_FAILURE() << "a cache entry holding another key was used";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(wrong_name.filename().string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("delete the file"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace blaberus
