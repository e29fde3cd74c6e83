// Walking on Bullet: ground_walking_tripod.yaml with the whole chain (tripod + NN IK + P control
// + averaged valves + muscles, signals logged at 100 Hz) against the same robot rigid-only on
// Bullet at the same step (joints held by a PD torque, six foot contacts). The ratio of the two
// rates is what the muscles, valves, controller and logging cost on top of Bullet.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "control/walking_controller.h"
#include "record/signal_files.h"
#include "tasks/bullet_rig.h"
#include "tasks/gait_sim.h"
#include "tasks/ik_support.h"
#include "tasks/task.h"

namespace {

using namespace blaberus;

const dsl::LoadedScenario& scenario() {
  static const auto loaded = dsl::load_scenario(std::filesystem::path(BLABERUS_SOURCE_DIR) / "scenarios/ground_walking_tripod.yaml");
  return loaded;
}

void BM_WalkingFullChainBullet(benchmark::State& state) {
  const auto& loaded = scenario();
  const auto model = tasks::compile_and_validate(loaded);
  const auto plan = tasks::plan_gait(loaded, model);
  const auto dir = std::filesystem::temp_directory_path() / "blaberus-walking-bench";
  double simulated = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto rig = tasks::make_bullet_rig(loaded, model);
    control::WalkingControllerSetup setup;
    setup.model = &model;
    setup.paths = plan.paths;
    setup.pep_ranges = plan.pep_ranges;
    setup.gait = &loaded.scenario.gait;
    setup.initial_phases = tasks::initial_phases(loaded.scenario);
    for (const auto& leg : model.legs) setup.solvers.push_back(tasks::make_leg_solver(loaded, model, leg, loaded.scenario.ik.method));
    setup.control_dt = 1e-3;
    setup.pneumatics = &rig->pneumatics;
    setup.joint_control = control::make_controller(loaded.scenario.joint_control, true, rig->pneumatics);
    control::WalkingController controller(std::move(setup), *rig->plant);
    const std::vector<double> q0(controller.joint_targets().begin(), controller.joint_targets().end());
    tasks::place_rig(*rig, loaded, model, q0);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    record::SignalRegistry registry;
    record::attach_signal_files(registry, dir, {.csv = true});
    std::vector<record::SignalId> ids;
    for (int j = 0; j < model.joint_count(); ++j) {
      ids.push_back(registry.add("q" + std::to_string(j), "rad", 10));
      ids.push_back(registry.add("q_des" + std::to_string(j), "rad", 10));
    }
    for (int l = 0; l < 48; ++l) ids.push_back(registry.add("p" + std::to_string(l), "Pa", 10));
    registry.freeze();
    state.ResumeTiming();
    sim::RunLoop loop(*rig->plant, rig->plant->clock().rate_from_ticks("control", tasks::control_ticks(loaded)));
    sim::RunOptions ro;
    ro.duration = rig->plant->clock().ticks("bench", 2.0);
    const auto r = loop.run(ro, [&](const sim::Sensors& s, sim::Commands& c) { controller(s, c); },
                            [&](const sim::StepView& v) {
                              if (v.step % 10 != 0) return;
                              std::size_t k = 0;
                              for (int j = 0; j < model.joint_count(); ++j) {
                                registry.set(ids[k++], v.sensors.joint(j).angle.value_or(0.0));
                                registry.set(ids[k++], controller.joint_targets()[static_cast<std::size_t>(j)]);
                              }
                              for (int l = 0; l < 48; ++l) registry.set(ids[k++], rig->plant->pneumatic_state()->lines[static_cast<std::size_t>(l)].pressure);
                              registry.sample(v.step, v.time.seconds);
                            });
    registry.close();
    if (r.status == sim::RunStatus::Failed) state.SkipWithError(r.summary().c_str());
    simulated += rig->plant->clock().seconds(r.end);
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WalkingFullChainBullet)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_RigidOnlyBullet(benchmark::State& state) {
  const auto& loaded = scenario();
  const auto model = tasks::compile_and_validate(loaded);
  auto rig = tasks::make_bullet_rig(loaded, model);
  std::vector<double> q0(static_cast<std::size_t>(model.joint_count()));
  for (const auto& leg : model.legs)
    for (int j = 0; j < leg.dof(); ++j) q0[static_cast<std::size_t>(leg.first_joint + j)] = leg.rom[static_cast<std::size_t>(j)].mid();
  double simulated = 0;
  for (auto _ : state) {
    state.PauseTiming();
    tasks::place_rig(*rig, loaded, model, q0);
    sim::BulletWorldOptions o;
    o.foot_radius = loaded.scenario.dynamics.feet.active().radius.si;
    sim::BulletWorld world(rig->dynamics, o, rig->ground);
    world.set_state(rig->plant->world().body_pose(), q0);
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
