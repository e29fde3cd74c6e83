// Gait speed: the Cruse network + NN IK for six legs + the kinematic plant at a 1 kHz control
// rate, signals logged at 100 Hz to signals.csv; reported as simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "record/signal_files.h"
#include "tasks/gait_sim.h"
#include "tasks/task.h"

namespace {

using namespace blaberus;

void BM_GaitCruseNnKinematic(benchmark::State& state) {
  const auto file = std::filesystem::path(BLABERUS_SOURCE_DIR) / "scenarios/gait_cruse.yaml";
  const auto loaded = dsl::load_scenario(file, {dsl::parse_override("gait.duration=10 s"), dsl::parse_override("gait.plant.lag=0 s")});
  const auto model = tasks::compile_and_validate(loaded);
  const auto plan = tasks::plan_gait(loaded, model);
  const auto dir = std::filesystem::temp_directory_path() / "blaberus-gait-bench";
  double simulated = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    record::SignalRegistry registry;
    record::attach_signal_files(registry, dir, {.csv = true});
    tasks::GaitSimOptions o;
    o.registry = &registry;
    o.keep_traces = false;
    const auto r = tasks::simulate_gait(loaded, model, plan, o);
    registry.close();
    if (!r.run.ok()) state.SkipWithError(r.run.summary().c_str());
    simulated += r.end_time;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_GaitCruseNnKinematic)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
