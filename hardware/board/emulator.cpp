#include "board/emulator.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include "assemble/controller_run.h"
#include "assemble/gait_plan.h"
#include "assemble/scenario_pneumatics.h"
#include "common/atomic_file.h"
#include "common/errors.h"
#include "link/link_key.h"
#include "plant/hardware_plant.h"

namespace blaberus::hardware {
namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

}  // namespace

BoardEmulator::BoardEmulator(const dsl::LoadedScenario& loaded, const model::Model& model, std::unique_ptr<ByteChannel> channel, EmulatorOptions o)
    : loaded_(loaded), model_(model), o_(std::move(o)) {
  const auto& s = loaded.scenario;
  if (!s.robot.pneumatics) throw InputError(dsl::source_of(loaded, "robot"), "robot", "the board emulator drives valves: the robot needs a pneumatics block");
  pm_ = assemble::scenario_pneumatics(loaded, model, false);
  setup_ = assemble::hardware_setup(loaded, model, *pm_);
  for (const auto& f : o_.faults) plan_.push_back(parse_fault(f, setup_.map));
  period_ = 1.0 / s.gait.control_rate.si;
  const auto key = LinkKey::from_file(dsl::path_from_key(loaded, "hardware.transport.key_file", s.hardware.transport.key_file));

  const auto plan = assemble::plan_gait(loaded, model);
  const auto q0 = assemble::controller_start_pose(loaded, model, plan, &*pm_, HardwarePlant::declaration(seam::layout_of(model)));
  rig_ = assemble::make_bullet_rig(loaded, model, &*pm_);
  // With air ramps the robot rests vented until the controller brings the air up, as the real one does.
  assemble::place_rig(*rig_, loaded, model, q0, !s.hardware.pressurisation.ramp);

  std::vector<std::pair<double, double>> rom;
  for (const auto& j : pm_->joints) rom.emplace_back(j.rom_min, j.rom_max);
  const auto& sc = s.dynamics.sensors;
  const auto& em = s.hardware.emulator;
  sensors_ = std::make_unique<EmulatedSensors>(setup_.map, *setup_.calibration, rom,
                                               SensorEffects{em.hysteresis.si, em.end_nonlinearity.si, sc.angle_noise.si, sc.pressure_noise.si, sc.lag.si},
                                               s.seed + 1);
  auto fc = std::make_unique<FaultyChannel>(std::move(channel));
  faults_ = fc.get();
  for (const auto& f : plan_)
    if (f.type == FaultType::Replay) faults_->record(true);  // replay re-sends frames of this session
  endpoint_ = std::make_unique<BoardEndpoint>(std::move(fc), key, setup_.map.outputs, setup_.map.inputs, setup_.input_bits);
  duties_.assign(static_cast<std::size_t>(model.valve_count()), 0.0);
  counts_.assign(static_cast<std::size_t>(setup_.map.inputs), 0);
  pressures_.assign(pm_->lines.size(), pm_->atmosphere);
  opened_.assign(static_cast<std::size_t>(setup_.map.outputs), 0);
}

BoardEmulator::~BoardEmulator() = default;

void BoardEmulator::write_truth(std::span<const double> q, double t) {
  // The lab's protractor and reference gauge: what the robot really does, a few times a second.
  const auto now = Clock::now();
  if (now < next_truth_) return;
  next_truth_ = now + seconds(0.02);
  const auto& lay = rig_->bullet->layout();
  std::string head = "t", row = fmt::format("{:.4f}", t);
  for (int j = 0; j < lay.joint_count(); ++j) {
    head += "," + lay.joint_name(j);
    row += fmt::format(",{:.3f}", q[static_cast<std::size_t>(j)] * 180.0 / std::numbers::pi);
  }
  for (std::size_t l = 0; l < pressures_.size(); ++l) {
    head += "," + lay.joint_name(static_cast<int>(l / 2)) + (l % 2 ? ".extensor" : ".flexor");
    row += fmt::format(",{:.3f}", (pressures_[l] - pm_->atmosphere) / 6894.757293168361);
  }
  write_file_atomic(o_.truth, head + "\n" + row + "\n");
}

void BoardEmulator::apply_faults(double t) {
  for (auto& f : plan_) {
    if (f.done || t < f.at) continue;
    f.done = true;
    fmt::print(stderr, "blaberus-board: injecting {} at {:.3f} s\n", f.text, t);
    switch (f.type) {
      case FaultType::Drop: faults_->drop_next(f.count); break;
      case FaultType::Corrupt: faults_->corrupt_next(f.count); break;
      case FaultType::Reorder: faults_->hold_next_for_reorder(); break;
      case FaultType::Replay: {
        const auto& sent = faults_->recorded();
        const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(f.count), sent.size());
        for (std::size_t i = sent.size() - n; i < sent.size(); ++i) faults_->send_raw(sent[i]), ++replayed_;
        break;
      }
      case FaultType::Delay: faults_->delay(std::chrono::microseconds(static_cast<long>(f.delay * 1e6))); break;
      case FaultType::Silence: silent_ = true; break;
      case FaultType::Exit: break;  // run() handles it
      case FaultType::Stuck: stuck_.emplace_back(f.channel, f.value); break;
      case FaultType::Estop: estop_ = estop_button_ = true; break;
    }
  }
}

void BoardEmulator::step_plant(bool have_command) {
  auto& plant = *rig_->bullet;
  seam::Commands cmd(plant.layout());
  const bool safe = estop_ || watchdog_tripped_ || !have_command;
  for (int j = 0; j < cmd.joint_count(); ++j) {
    std::array<double, seam::kValvesPerJoint> d{};
    for (int k = 0; k < seam::kValvesPerJoint; ++k) {
      const double duty = duties_[static_cast<std::size_t>(j * seam::kValvesPerJoint + k)];
      // Safe state: every valve closed, or every outlet open when the scenario vents.
      d[static_cast<std::size_t>(k)] = !safe ? duty : (loaded_.scenario.hardware.safe_state == dsl::SafeStateKind::Vent && k % 2 == 1 ? 1.0 : 0.0);
    }
    cmd.set_duties(j, d);
  }
  plant.write(cmd);
  const seam::Ticks ticks = plant.clock().ticks("control period", period_);
  plant.advance(ticks);
  if (plant.faulted()) throw RunError("the emulated robot's simulation failed: " + plant.faults().front().message);
  ++steps_;
}

int BoardEmulator::run(const std::atomic<bool>& stop) {
  auto& plant = *rig_->bullet;
  const double board_watchdog = loaded_.scenario.hardware.emulator.board_watchdog.si;
  BoardEndpoint::Command command;
  bool started = false;
  Clock::time_point first{}, last_command{};
  Clock::time_point next = Clock::now();
  double t = 0;
  while (!stop.load()) {
    const Clock::time_point now = Clock::now();
    // Newest valid command (invalid frames are counted and dropped inside the endpoint).
    bool fresh = false;
    const Clock::time_point wait_until = o_.lockstep && started ? now + seconds(board_watchdog) : now;
    while (endpoint_->poll(command, wait_until)) {
      fresh = true;
      if (!o_.lockstep) continue;
      break;
    }
    // A new session clears the board's latched safe state (PROTOCOL.md, "heartbeats and watchdogs").
    if (endpoint_->session_id() != session_) {
      session_ = endpoint_->session_id();
      estop_ = estop_button_ = watchdog_tripped_ = false;
      std::fill(opened_.begin(), opened_.end(), 0);  // the summary's outputs are the last session's
      started = false;
    }
    if (fresh) {
      ++commands_;
      last_command = Clock::now();
      if (!started) started = true, first = last_command;
      for (std::size_t c = 0; c < command.duties.size() && c < setup_.map.valve_of_output.size(); ++c)
        if (const int v = setup_.map.valve_of_output[c]; v >= 0) {
          duties_[static_cast<std::size_t>(v)] = command.duties[c] / static_cast<double>(kDutyFull);
          if (!command.estop) max_duty_ = std::max(max_duty_, duties_[static_cast<std::size_t>(v)]);
          if (command.duties[c] > 0) ++opened_[c];
        }
      for (std::size_t v = 0; v + 1 < duties_.size(); v += 2)
        if (duties_[v] > 0 && duties_[v + 1] > 0) ++both_open_;  // an inlet and the outlet of one muscle
      if (command.estop) estop_ = true;
    }
    if (started) {
      t = o_.lockstep ? static_cast<double>(steps_) * period_ : std::chrono::duration<double>(Clock::now() - first).count();
      if (!watchdog_tripped_ && std::chrono::duration<double>(Clock::now() - last_command).count() > board_watchdog) watchdog_tripped_ = true;
      apply_faults(t);
      for (const auto& f : plan_)
        if (f.done && f.type == FaultType::Exit) {
          fmt::print(stderr, "blaberus-board: exiting at {:.3f} s as told (fault {})\n", t, f.text);
          return 3;
        }
      if (o_.duration > 0 && t >= o_.duration) break;
      if (!o_.lockstep || fresh) step_plant(true);
    }
    // The readings, as the board's A/D would take them.
    const auto q = plant.joint_angles();
    if (const auto* ps = plant.pneumatic_state())
      for (std::size_t l = 0; l < pressures_.size(); ++l) pressures_[l] = ps->lines[l].pressure;
    sensors_->read(q, pressures_, period_, counts_);
    if (!o_.truth.empty()) write_truth(q, t);
    for (const auto& [c, v] : stuck_) counts_[static_cast<std::size_t>(c)] = static_cast<std::uint16_t>(v);
    std::uint16_t status = 0;
    if (estop_ || watchdog_tripped_) status |= kBoardSafeState;
    if (watchdog_tripped_) status |= kBoardWatchdog;
    if (estop_button_) status |= kBoardEstop;
    if (endpoint_->in_session() && !silent_) endpoint_->send_inputs(counts_, status), ++sensor_frames_;
    if (!o_.lockstep || !started) {
      next += seconds(period_);
      if (next < Clock::now()) next = Clock::now();  // fell behind: no burst to catch up
      std::this_thread::sleep_until(next);
    }
  }
  return 0;
}

nlohmann::json BoardEmulator::summary() const {
  const auto c = endpoint_->counters();
  nlohmann::json injected = nlohmann::json::array();
  // Which board outputs any command opened, and in how many frames: what a valve test drove.
  nlohmann::json opened = nlohmann::json::object();
  for (std::size_t c = 0; c < opened_.size(); ++c)
    if (opened_[c] > 0) opened[std::to_string(c)] = opened_[c];
  for (const auto& p : plan_) injected.push_back({{"fault", p.text}, {"injected", p.done}});
  return {{"commands", commands_}, {"plant_steps", steps_}, {"plant_seconds", static_cast<double>(steps_) * period_},
          {"watchdog_tripped", watchdog_tripped_}, {"estop", estop_}, {"estop_button", estop_button_},
          {"link", {{"received", c.received}, {"accepted", c.accepted}, {"dropped", c.dropped()}, {"wrong_peer", c.wrong_peer}, {"bad_crc", c.bad_crc},
                    {"bad_mac", c.bad_mac}, {"replayed", c.replayed}, {"stale_session", c.stale_session}, {"malformed", c.malformed}}},
          {"sensor_frames", sensor_frames_}, {"max_duty_commanded", max_duty_}, {"replayed_frames", replayed_},
          {"opened_outputs", opened}, {"muscle_frames_with_inlet_and_outlet_open", both_open_},
          {"faults", injected}};
}

}  // namespace blaberus::hardware
