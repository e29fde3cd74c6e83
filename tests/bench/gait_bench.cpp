// Gait speed: the Cruse network + NN IK for six legs + the kinematic plant at a 1 kHz control
// rate, assembled as the gait task assembles it, signals logged at 100 Hz to signals.csv;
// reported as simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include <filesystem>

#include <cmath>

#include "assemble/controller_run.h"
#include "tasks/task.h"

namespace {

using namespace blaberus;

void BM_GaitCruseNnKinematic(benchmark::State& state) {
  const auto file = std::filesystem::path(BLABERUS_SOURCE_DIR) / "scenarios/gait_cruse.yaml";
  const auto loaded = dsl::load_scenario(file, {dsl::parse_override("gait.duration=10 s"), dsl::parse_override("gait.plant.lag=0 s")});
  const auto model = tasks::compile_and_validate(loaded);
  const auto plan = assemble::plan_gait(loaded, model);
  const int decimation = static_cast<int>(std::llround(loaded.scenario.gait.control_rate.si / loaded.scenario.gait.log_rate.si));
  const auto dir = std::filesystem::temp_directory_path() / "blaberus-gait-bench";
  double simulated = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    record::SignalRegistry registry;
    assemble::ControllerRun run(loaded, model, plan, registry, {.log_decimation = decimation, .keep = {"leg.**"}, .files = dir});
    const auto r = run.run({.duration = loaded.scenario.gait.duration.si, .duration_key = "gait.duration"});
    if (!r.ok()) state.SkipWithError(r.summary().c_str());
    simulated += run.plant_seconds();
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_GaitCruseNnKinematic)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
