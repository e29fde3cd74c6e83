#pragma once
// The board emulator behind blaberus-board: Robot V's I/O board as a program, with the pneumatic
// Bullet plant of the same scenario behind it. It speaks hardware/PROTOCOL.md over udp or a
// serial line, applies each command's duties to the simulated valves, and answers with sensor
// frames made the way the robot's electronics would (board/sensor_effects.h). It keeps its own
// watchdog, honours estop, and injects faults on command (board/fault_plan.h).
//
// Clock: `wall` (the default) advances the plant with the wall clock, one control period per
// period, as the robot does; `commands` advances it one control period per new command frame,
// so a machine too slow for real time (a sanitizer build) still gives the answer a fast one does.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "assemble/bullet_rig.h"
#include "assemble/hardware_rig.h"
#include "board/fault_plan.h"
#include "board/sensor_effects.h"
#include "link/board_endpoint.h"
#include "link/faulty_channel.h"

namespace blaberus::hardware {

struct EmulatorOptions {
  bool lockstep = false;              // --clock commands
  double duration = 0;                // [s] of run time after the first command; 0: until stopped
  std::vector<std::string> faults;    // --fault specs
  std::string truth;                  // --truth: where the true joint angles and line pressures go
};

class BoardEmulator {
 public:
  // Builds the plant (the scenario's Bullet plant at the controller's start pose) and the board
  // side of the link on `channel`. InputError for a scenario the hardware backend would refuse.
  BoardEmulator(const dsl::LoadedScenario& loaded, const model::Model& model, std::unique_ptr<ByteChannel> channel, EmulatorOptions o);
  ~BoardEmulator();

  // Serves until `stop`, the duration, or an exit fault. Returns the process's exit code: 0 when
  // it ran as asked, 3 for an exit fault (it "died").
  int run(const std::atomic<bool>& stop);

  nlohmann::json summary() const;  // counters and what was injected

 private:
  void apply_faults(double t);
  void step_plant(bool have_command);
  void write_truth(std::span<const double> q, double t);

  const dsl::LoadedScenario& loaded_;
  const model::Model& model_;
  EmulatorOptions o_;
  std::optional<pneumatics::PneumaticModel> pm_;
  assemble::HardwareSetup setup_;
  std::unique_ptr<assemble::BulletRig> rig_;
  FaultyChannel* faults_ = nullptr;  // owned by the endpoint
  std::unique_ptr<BoardEndpoint> endpoint_;
  std::unique_ptr<EmulatedSensors> sensors_;
  std::vector<PlannedFault> plan_;
  std::vector<double> duties_;  // per engine valve, what the valves do now
  std::vector<std::uint16_t> counts_;
  std::vector<double> pressures_;
  std::vector<std::pair<int, int>> stuck_;  // channel, count
  bool estop_ = false;         // the safe state by estop: a command's flag or the button
  bool estop_button_ = false;  // the board's emergency stop input (fault estop@T)
  bool watchdog_tripped_ = false, silent_ = false;
  std::uint64_t commands_ = 0, steps_ = 0, sensor_frames_ = 0, replayed_ = 0;
  double period_ = 1e-3;
  std::uint64_t session_ = 0;
  double max_duty_ = 0;  // the largest duty any command asked for (a dry run: 0)
  std::vector<std::uint64_t> opened_;  // per board output: command frames of the last session with it open
  std::uint64_t both_open_ = 0;        // muscle-frames with its inlet and outlet open together, every session
  std::chrono::steady_clock::time_point next_truth_{};
};

}  // namespace blaberus::hardware
