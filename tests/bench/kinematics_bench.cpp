// Forward kinematics evaluations per second for one leg (foot only, and the full pose).
#include <benchmark/benchmark.h>

#include "dsl/scenario.h"
#include "kinematics/forward.h"
#include "model/model.h"

namespace {

const blaberus::model::Model& robot5() {
  static const auto m = [] {
    blaberus::dsl::SourceMap s;
    const auto cfg = blaberus::dsl::load_robot(std::string(BLABERUS_SOURCE_DIR) + "/scenarios/robots/robot5.yaml", {}, &s);
    return blaberus::model::compile_model(cfg, "", &s);
  }();
  return m;
}

// Angles that change every iteration, so nothing is hoisted out of the loop.
std::vector<double> pose(const blaberus::model::LegModel& leg, std::size_t i) {
  std::vector<double> q;
  for (int j = 0; j < leg.dof(); ++j) {
    const auto& r = leg.rom[static_cast<std::size_t>(j)];
    q.push_back(r.min + (r.max - r.min) * static_cast<double>((i * 7 + static_cast<std::size_t>(j) * 13) % 101) / 100.0);
  }
  return q;
}

std::vector<std::vector<double>> poses(const blaberus::model::LegModel& leg) {
  std::vector<std::vector<double>> qs;
  for (std::size_t i = 0; i < 1024; ++i) qs.push_back(pose(leg, i));
  return qs;
}

void BM_FootPosition(benchmark::State& state, const char* leg_name) {
  const auto& leg = robot5().leg(leg_name);
  const auto qs = poses(leg);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(blaberus::kinematics::foot_position(leg, qs[i++ & 1023]));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK_CAPTURE(BM_FootPosition, RF, "RF");
BENCHMARK_CAPTURE(BM_FootPosition, RR, "RR");

void BM_FullPose(benchmark::State& state) {
  const auto& leg = robot5().leg("RF");
  const auto qs = poses(leg);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(blaberus::kinematics::forward_kinematics(leg, qs[i++ & 1023]));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_FullPose);

}  // namespace
