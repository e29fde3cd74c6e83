// Walking on Bullet: ground_walking_tripod.yaml with the whole chain, assembled exactly as a run
// assembles it (assemble::ControllerRun: tripod + NN IK + PD with the ground gains + averaged
// valves + muscles, every signal of a run logged at 100 Hz to signals.csv and kept in memory for
// the metrics), against the same robot rigid-only on Bullet at the same step (joints held by a PD
// torque, six foot contacts). The ratio of the two rates is what the muscles, valves, controller
// and logging cost on top of Bullet. The seed-faithful preset (seed_ground_walking_tripod.yaml:
// switching valves integrated at 0.1 ms, P control, eq. 40) runs through the same chain.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "assemble/bullet_rig.h"
#include "assemble/controller_run.h"
#include "assemble/scenario_pneumatics.h"
#include "record/signal_scheme.h"
#include "standing_start.h"
#include "tasks/task.h"

namespace {

using namespace blaberus;

const dsl::LoadedScenario& load(const char* file, const std::vector<std::string>& sets = {}) {
  static std::map<std::string, dsl::LoadedScenario> cache;
  std::string key = file;
  std::vector<dsl::Override> overrides;
  for (const auto& s : sets) key += " " + s, overrides.push_back(dsl::parse_override(s));
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, dsl::load_scenario(std::filesystem::path(BLABERUS_SOURCE_DIR) / "scenarios" / file, overrides)).first;
  return it->second;
}
const dsl::LoadedScenario& scenario() { return load("ground_walking_tripod.yaml"); }

void walk(benchmark::State& state, const char* file, const std::vector<std::string>& sets = {}) {
  const auto& loaded = load(file, sets);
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
// The larger step the convergence study passes (README): 2 ms, control at 500 Hz.
void BM_WalkingFullChainBullet2ms(benchmark::State& state) {
  walk(state, "ground_walking_tripod.yaml", {"dynamics.physics_step=2ms", "gait.control_rate=500Hz"});
}
BENCHMARK(BM_WalkingFullChainBullet)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WalkingFullChainBulletSeedPreset)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WalkingFullChainBullet2ms)->Unit(benchmark::kMillisecond)->Iterations(3);

// Joints at mid range put the front feet several centimetres above the others: this robot drops
// onto its middle and rear feet and rocks there, pitching 3-11 degrees (kept as the figure the
// README's history compares; BM_RigidOnlyStandingBullet stands on six feet).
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
    sim::BulletWorld world(rig->dynamics, assemble::bullet_world_options(loaded.scenario.dynamics), rig->ground);
    world.set_state(rig->bullet->world().body_pose(), q0);
    std::vector<double> tau(q0.size());
    state.ResumeTiming();
    for (int k = 0; k < 2000; ++k) {
      for (std::size_t j = 0; j < q0.size(); ++j) tau[j] = 40.0 * (q0[j] - world.q(static_cast<int>(j))) - 0.5 * world.qdot(static_cast<int>(j));
      world.step(1e-3, tau, Eigen::Vector3d::Zero());
    }
    simulated += 2.0;
    state.counters["body_z_end_in"] = world.body_pose().translation().z() / 0.0254;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RigidOnlyBullet)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same world with the robot really standing: the walking run's start pose on all six feet
// (bench::standing_start), held there by the same PD torque plus the inverse statics' standing
// torques; the twin of BM_RigidOnlyMuJoCo (mujoco_bench.cpp). sag_1s_mm: the body height after
// 1 s against the start (feet just touching), tilt_deg: the body's tilt at the end.
void BM_RigidOnlyStandingBullet(benchmark::State& state) {
  const auto& loaded = bench::standing_scenario();
  const auto model = tasks::compile_and_validate(loaded);
  const auto pm = assemble::scenario_pneumatics(loaded, model, false);
  auto rig = assemble::make_bullet_rig(loaded, model, &pm);
  const auto& start = bench::standing_start();
  std::vector<double> tau(start.q.size());
  double simulated = 0, sag = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::BulletWorld world(rig->dynamics, assemble::bullet_world_options(loaded.scenario.dynamics), rig->ground);
    world.set_state(start.body, start.q);
    state.ResumeTiming();
    for (int k = 0; k < 2000; ++k) {
      if (k == 1000) sag = world.body_pose().translation().z() - start.body.translation().z();
      for (std::size_t j = 0; j < tau.size(); ++j) tau[j] = start.hold[j] + 40.0 * (start.q[j] - world.q(static_cast<int>(j))) - 0.5 * world.qdot(static_cast<int>(j));
      world.step(1e-3, tau, Eigen::Vector3d::Zero());
    }
    simulated += 2.0;
    state.counters["sag_1s_mm"] = sag * 1e3;
    state.counters["tilt_deg"] = std::acos(std::clamp(world.body_pose().rotation()(2, 2), -1.0, 1.0)) * 180 / M_PI;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RigidOnlyStandingBullet)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same walk without the pneumatic chain: the full chain's own desired joint angles (recorded
// once, every control tick, from the same start) tracked by a PD torque on the same world. A
// walking robot's contacts come and go and its feet slide, which a standing one's do not; this
// baseline has the same contacts, so the ratio to it is what muscles, valves, sensors,
// controller and logging cost.
struct RecordedWalk {
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  std::vector<double> q0;
  std::vector<std::vector<double>> q_des;  // [tick][joint]
};

const RecordedWalk& recorded_walk() {
  static const RecordedWalk w = [] {
    const auto& loaded = scenario();
    const auto model = tasks::compile_and_validate(loaded);
    const auto plan = assemble::plan_gait(loaded, model);
    record::SignalRegistry registry;
    assemble::RecordingOptions recording;
    recording.keep = {"joint.*.*.q_des"};
    assemble::ControllerRun run(loaded, model, plan, registry, recording);
    RecordedWalk r;
    const auto& world = dynamic_cast<assemble::BulletRig&>(run.rig()).bullet->world();
    r.body = world.body_pose();
    for (int j = 0; j < model.joint_count(); ++j) r.q0.push_back(world.q(j));
    run.run({.duration = 2.0, .duration_key = "bench"});
    const auto& layout = run.rig().plant().layout();
    std::vector<const std::vector<double>*> cols;
    for (int j = 0; j < model.joint_count(); ++j) cols.push_back(&run.memory().find(record::joint_signal(layout.joint_name(j), "q_des"))->v);
    for (std::size_t k = 0; k < cols.front()->size(); ++k) {
      r.q_des.emplace_back();
      for (const auto* c : cols) r.q_des.back().push_back((*c)[k]);
    }
    return r;
  }();
  return w;
}

void BM_RigidOnlyWalkingBullet(benchmark::State& state) {
  const auto& loaded = scenario();
  const auto model = tasks::compile_and_validate(loaded);
  const auto pm = assemble::scenario_pneumatics(loaded, model, false);
  auto rig = assemble::make_bullet_rig(loaded, model, &pm);
  const auto& walk = recorded_walk();
  const int ticks = static_cast<int>(walk.q_des.size());
  double simulated = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::BulletWorld world(rig->dynamics, assemble::bullet_world_options(loaded.scenario.dynamics), rig->ground);
    world.set_state(walk.body, walk.q0);
    std::vector<double> tau(walk.q0.size());
    state.ResumeTiming();
    for (int k = 0; k < ticks; ++k) {
      const auto& qd = walk.q_des[static_cast<std::size_t>(k)];
      for (std::size_t j = 0; j < tau.size(); ++j) tau[j] = 40.0 * (qd[j] - world.q(static_cast<int>(j))) - 0.5 * world.qdot(static_cast<int>(j));
      world.step(1e-3, tau, Eigen::Vector3d::Zero());
    }
    simulated += 1e-3 * ticks;
    state.counters["body_x_end_in"] = (world.body_pose().translation().x() - walk.body.translation().x()) / 0.0254;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RigidOnlyWalkingBullet)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
