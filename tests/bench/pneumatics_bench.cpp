// The whole robot's pneumatics (48 lines with their muscles, 96 valves, the shared supply) for
// one simulated second: the averaged valve model at 2 kHz substeps (target: under 10 ms, 1 % of
// a core's real time) and the switching model at 10 kHz beside it. Plant steps of 1 ms, valve
// duties from a 100 Hz controller, every joint moving, joint torques every substep.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "dsl/scenario.h"
#include "pneumatics/system.h"

namespace {

using namespace blaberus;

struct Bench {
  model::Model model;
  pneumatics::PneumaticModel pm;
};

const Bench& robot() {
  static const Bench b = [] {
    dsl::SourceMap sources;
    const auto cfg = dsl::load_robot(std::string(BLABERUS_SOURCE_DIR) + "/scenarios/robots/robot5.yaml", {}, &sources);
    Bench r{model::compile_model(cfg, "", &sources), {}};
    r.pm = pneumatics::compile_pneumatics(*cfg.pneumatics, r.model, dsl::ForceModelKind::Sarosi, &sources);
    return r;
  }();
  return b;
}

void simulate_one_second(benchmark::State& state, dsl::ValveModelKind model, double substep) {
  const auto& pm = robot().pm;
  const std::size_t nj = pm.joints.size();
  std::vector<double> q(nj), qdot(nj), tau(nj), duties(static_cast<std::size_t>(pm.valve_count()));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const pneumatics::PneumaticOptions opt{model, substep};
  for (auto _ : state) {
    for (std::size_t j = 0; j < nj; ++j) q[j] = 0.5 * (pm.joints[j].rom_min + pm.joints[j].rom_max);
    auto s = pneumatics::initial_state(pm, q);
    for (int step = 0; step < 1000; ++step) {  // 1 ms plant steps
      if (step % 10 == 0) {  // 100 Hz control: a signed demand per joint, as the joint controller maps it
        for (std::size_t j = 0; j < nj; ++j) {
          const double d = u(rng);
          duties[4 * j + 0] = duties[4 * j + 3] = d > 0 ? d : 0.0;
          duties[4 * j + 1] = duties[4 * j + 2] = d < 0 ? -d : 0.0;
        }
        pneumatics::set_duties(pm, s, duties);
      }
      for (std::size_t j = 0; j < nj; ++j) qdot[j] = 0.5 * std::sin(1e-3 * step + static_cast<double>(j));
      pneumatics::advance(pm, opt, s, q, qdot, 1e-3, tau);
      for (std::size_t j = 0; j < nj; ++j) q[j] += qdot[j] * 1e-3;
    }
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
  state.counters["substeps_per_sim_s"] = 1.0 / substep;
  state.counters["lines"] = pm.line_count();
  state.counters["muscles"] = pm.muscle_count();
  state.counters["valves"] = pm.valve_count();
}

void BM_Pneumatics_Averaged_2kHz_PerSimSecond(benchmark::State& state) {
  simulate_one_second(state, dsl::ValveModelKind::Averaged, 5e-4);
}
BENCHMARK(BM_Pneumatics_Averaged_2kHz_PerSimSecond)->Unit(benchmark::kMillisecond);

void BM_Pneumatics_Switching_10kHz_PerSimSecond(benchmark::State& state) {
  simulate_one_second(state, dsl::ValveModelKind::Switching, 1e-4);
}
BENCHMARK(BM_Pneumatics_Switching_10kHz_PerSimSecond)->Unit(benchmark::kMillisecond);

}  // namespace
