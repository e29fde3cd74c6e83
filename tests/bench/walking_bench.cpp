// Walking on Bullet: ground_walking_tripod.yaml with the whole chain, assembled exactly as a run
// assembles it (assemble::ControllerRun: tripod + NN IK + PD with the ground gains + averaged
// valves + muscles, every signal of a run logged at 100 Hz to signals.csv and kept in memory for
// the metrics), against the same robot rigid-only on Bullet at the same step (joints held by a PD
// torque, six foot contacts). The ratio of the two rates is what the muscles, valves, controller
// and logging cost on top of Bullet. The seed-faithful preset (seed_ground_walking_tripod.yaml:
// switching valves integrated at 0.1 ms, P control, eq. 40) runs through the same chain.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "assemble/bullet_rig.h"
#include "assemble/controller_run.h"
#include "assemble/scenario_pneumatics.h"
#include "tasks/task.h"

namespace {

using namespace blaberus;

const dsl::LoadedScenario& load(const char* file) {
  static std::map<std::string, dsl::LoadedScenario> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, dsl::load_scenario(std::filesystem::path(BLABERUS_SOURCE_DIR) / "scenarios" / file)).first;
  return it->second;
}
const dsl::LoadedScenario& scenario() { return load("ground_walking_tripod.yaml"); }

void walk(benchmark::State& state, const char* file) {
  const auto& loaded = load(file);
  const auto model = tasks::compile_and_validate(loaded);
  const auto plan = assemble::plan_gait(loaded, model);
  const auto dir = std::filesystem::temp_directory_path() / "blaberus-walking-bench";
  const int decimation = static_cast<int>(std::llround(loaded.scenario.gait.control_rate.si / loaded.scenario.gait.log_rate.si));
  double simulated = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    record::SignalRegistry registry;
    assemble::ControllerRun run(loaded, model, plan, registry, {.log_decimation = decimation, .keep = tasks::walking_analysed_signals(), .files = dir});
    state.ResumeTiming();
    const auto r = run.run({.duration = 2.0, .duration_key = "bench"});
    if (r.status == seam::RunStatus::Failed) state.SkipWithError(r.summary().c_str());
    simulated += run.plant_seconds();
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
void BM_WalkingFullChainBullet(benchmark::State& state) { walk(state, "ground_walking_tripod.yaml"); }
void BM_WalkingFullChainBulletSeedPreset(benchmark::State& state) { walk(state, "seed_ground_walking_tripod.yaml"); }
BENCHMARK(BM_WalkingFullChainBullet)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WalkingFullChainBulletSeedPreset)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_RigidOnlyBullet(benchmark::State& state) {
  const auto& loaded = scenario();
  const auto model = tasks::compile_and_validate(loaded);
  const auto pm = assemble::scenario_pneumatics(loaded, model, false);
  auto rig = assemble::make_bullet_rig(loaded, model, &pm);
  std::vector<double> q0(static_cast<std::size_t>(model.joint_count()));
  for (const auto& leg : model.legs)
    for (int j = 0; j < leg.dof(); ++j) q0[static_cast<std::size_t>(leg.first_joint + j)] = leg.rom[static_cast<std::size_t>(j)].mid();
  double simulated = 0;
  for (auto _ : state) {
    state.PauseTiming();
    assemble::place_rig(*rig, loaded, model, q0);
    sim::BulletWorldOptions o;
    o.foot_radius = loaded.scenario.dynamics.feet.active().radius.si;
    sim::BulletWorld world(rig->dynamics, o, rig->ground);
    world.set_state(rig->bullet->world().body_pose(), q0);
    std::vector<double> tau(q0.size());
    state.ResumeTiming();
    for (int k = 0; k < 2000; ++k) {
      for (std::size_t j = 0; j < q0.size(); ++j) tau[j] = 40.0 * (q0[j] - world.q(static_cast<int>(j))) - 0.5 * world.qdot(static_cast<int>(j));
      world.step(1e-3, tau, Eigen::Vector3d::Zero());
    }
    simulated += 2.0;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RigidOnlyBullet)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
