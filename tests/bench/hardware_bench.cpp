// The hardware backend's two timing figures (README "The real robot"):
//  - the control computation of one cycle for all 24 joints: the walking controller (tripod,
//    NN IK, PD joint control to 96 valve duties) on hardware sensors (fused angles, pressures),
//    then the safety layer (rate limit, soft limits, pressure limits, interlock); target < 50 us;
//  - the loop itself at 1 kHz through the udp board emulator (blaberus-board, started here over
//    loopback): period and wake-up jitter p50/p99/max and the signal rows dropped (target 0).
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <csignal>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "assemble/controller_run.h"
#include "assemble/controller_setup.h"
#include "assemble/hardware_rig.h"
#include "assemble/scenario_pneumatics.h"
#include "link/link_key.h"
#include "plant/output_guard.h"
#include "tasks/task.h"

namespace {

using namespace blaberus;

std::filesystem::path work() { return std::filesystem::temp_directory_path() / "blaberus-hardware-bench"; }

dsl::LoadedScenario scenario() {
  std::filesystem::create_directories(work());
  const auto key = work() / "board.key";
  if (!std::filesystem::exists(key)) hardware::write_key_file(key.string(), hardware::LinkKey::generate());
  return dsl::load_scenario(std::filesystem::path(BLABERUS_SOURCE_DIR) / "scenarios/hardware_air_walking.yaml",
                            {dsl::parse_override("hardware.transport.key_file=" + key.string()), dsl::parse_override("hardware.transport.udp.port=47510"),
                             dsl::parse_override("hardware.transport.udp.local_port=47511")});
}

void BM_HardwareControlCycle(benchmark::State& state) {
  const auto loaded = scenario();
  const auto model = tasks::compile_and_validate(loaded);
  const auto pm = assemble::scenario_pneumatics(loaded, model, true);
  const auto plan = assemble::plan_gait(loaded, model);
  const auto layout = seam::layout_of(model);
  const double dt = 1.0 / loaded.scenario.gait.control_rate.si;
  control::WalkingController controller(assemble::walking_controller_setup(loaded, model, plan, &pm, dt, {}),
                                        hardware::HardwarePlant::declaration(layout));
  const auto setup = assemble::hardware_setup(loaded, model, pm);
  hardware::OutputGuard guard(setup.options.guard);
  seam::Sensors sensors(layout);
  seam::Commands commands(layout);
  std::vector<double> requested(static_cast<std::size_t>(layout.valve_count())), sent(requested.size()), angles(24), pressures(48, 3e5);
  std::int64_t tick = 0;
  for (auto _ : state) {
    // The robot where the controller wants it, a little off: what a tracking loop sees.
    const auto q = controller.joint_targets();
    sensors.time = {tick, static_cast<double>(tick) * dt};
    for (int j = 0; j < layout.joint_count(); ++j) {
      angles[static_cast<std::size_t>(j)] = q[static_cast<std::size_t>(j)] + 0.01;
      sensors.joint(j).angle = angles[static_cast<std::size_t>(j)];
      sensors.joint(j).flexor_pressure = sensors.joint(j).extensor_pressure = 3e5;
    }
    controller(sensors, commands);
    for (int j = 0; j < commands.joint_count(); ++j)
      for (int k = 0; k < 4; ++k) requested[static_cast<std::size_t>(4 * j + k)] = commands.joint(j).duty[static_cast<std::size_t>(k)];
    guard.apply(requested, angles, pressures, sent);
    benchmark::DoNotOptimize(sent.data());
    ++tick;
  }
}
BENCHMARK(BM_HardwareControlCycle)->Unit(benchmark::kMicrosecond);

void BM_HardwareLoopUdpEmulator(benchmark::State& state) {
  const auto loaded = scenario();
  const auto model = tasks::compile_and_validate(loaded);
  const auto plan = assemble::plan_gait(loaded, model);
  const std::string board = BLABERUS_BOARD;
  const std::string key = (work() / "board.key").string();
  for (auto _ : state) {
    state.PauseTiming();
    const pid_t pid = fork();
    if (pid == 0) {
      freopen("/dev/null", "w", stdout);
      freopen("/dev/null", "w", stderr);
      execl(board.c_str(), board.c_str(), loaded.file.c_str(), "--set", ("hardware.transport.key_file=" + key).c_str(), "--set",
            "hardware.transport.udp.port=47510", "--set", "hardware.transport.udp.local_port=47511", static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::seconds(3));  // the emulator compiles its model and plant
    const auto dir = work() / "run";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    record::SignalRegistry registry;
    auto run = std::make_unique<assemble::ControllerRun>(loaded, model, plan, registry,
                                                         assemble::RecordingOptions{.log_decimation = 10, .keep = tasks::walking_analysed_signals(), .files = dir});
    state.ResumeTiming();
    const auto r = run->run({.duration = 10.0, .duration_key = "bench"});
    state.PauseTiming();
    nlohmann::json m;
    run->rig().add_metrics(m);
    const auto& loop = m["hardware"]["loop"];
    state.counters["period_p50_us"] = loop["period_us"]["p50"].get<double>();
    state.counters["period_p99_us"] = loop["period_us"]["p99"].get<double>();
    state.counters["period_max_us"] = loop["period_us"]["max"].get<double>();
    state.counters["jitter_p50_us"] = loop["jitter_us"]["p50"].get<double>();
    state.counters["jitter_p99_us"] = loop["jitter_us"]["p99"].get<double>();
    state.counters["jitter_max_us"] = loop["jitter_us"]["max"].get<double>();
    state.counters["overruns"] = loop["overruns"].get<double>();
    state.counters["work_p99_us"] = loop["work_us"]["p99"].get<double>();
    state.counters["frames_dropped"] = static_cast<double>(m["hardware"]["link"]["dropped"].get<std::uint64_t>());
    state.counters["rows_dropped"] = static_cast<double>(run->rows_dropped());
    run.reset();
    kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
    if (!r.ok()) state.SkipWithError(r.summary().c_str());
    state.ResumeTiming();
  }
}
BENCHMARK(BM_HardwareLoopUdpEmulator)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
