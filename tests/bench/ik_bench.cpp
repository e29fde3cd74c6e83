// IK speed: network inference, MMP from the mid-range pose, and MMP warm-started from the
// previous pose along the seed's validation loop (the online use at 1 kHz for six legs).
#include <benchmark/benchmark.h>

#include "dsl/scenario.h"
#include "ik/mmp.h"
#include "ik/seed_paths.h"
#include "ik/weights_file.h"
#include "model/model.h"

namespace {

using namespace blaberus;

const model::Model& robot() {
  static const model::Model m = [] {
    dsl::SourceMap sources;
    return model::compile_model(dsl::load_robot(std::string(BLABERUS_SOURCE_DIR) + "/scenarios/robots/robot5.yaml", {}, &sources));
  }();
  return m;
}

const char* leg_name(int i) { return i == 0 ? "RF" : i == 1 ? "RM" : "RR"; }

// 1 kHz over a 1.2 s loop: neighbouring targets are what a walking controller asks for.
const ik::FootLoop& loop(const std::string& type) {
  static std::map<std::string, ik::FootLoop> loops;
  auto it = loops.find(type);
  if (it == loops.end()) it = loops.emplace(type, ik::sample_loop(ik::seed_path(type), 1200, 1.2)).first;
  return it->second;
}

void BM_NetworkIk(benchmark::State& state) {
  const auto& leg = robot().leg(leg_name(static_cast<int>(state.range(0))));
  const ik::NetworkIk net(leg, ik::load_weights(std::string(BLABERUS_SOURCE_DIR) + "/scenarios/ik/robot5_" + leg.type + ".json"));
  const auto& pts = loop(leg.type).p;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(net.solve(pts[i]));
    i = (i + 1) % pts.size();
  }
  state.SetLabel(leg.name);
}
BENCHMARK(BM_NetworkIk)->DenseRange(0, 2);

void BM_MmpFromMidRange(benchmark::State& state) {
  const auto& leg = robot().leg(leg_name(static_cast<int>(state.range(0))));
  const auto& pts = loop(leg.type).p;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik::solve_ik_mmp(leg, pts[i]));
    i = (i + 7) % pts.size();
  }
  state.SetLabel(leg.name);
}
BENCHMARK(BM_MmpFromMidRange)->DenseRange(0, 2);

void BM_MmpWarmAlongPath(benchmark::State& state) {
  const auto& leg = robot().leg(leg_name(static_cast<int>(state.range(0))));
  const auto& pts = loop(leg.type).p;
  ik::JointVector q = ik::solve_ik_mmp(leg, pts[0]).q;
  std::size_t i = 1;
  for (auto _ : state) {
    const auto r = ik::solve_ik_mmp_from(leg, pts[i], ik::as_span(q));
    q = r.q;
    benchmark::DoNotOptimize(q);
    i = (i + 1) % pts.size();
  }
  state.SetLabel(leg.name);
}
BENCHMARK(BM_MmpWarmAlongPath)->DenseRange(0, 2);

}  // namespace
