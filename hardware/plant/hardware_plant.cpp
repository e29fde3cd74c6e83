#include "plant/hardware_plant.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.h"

namespace blaberus::hardware {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

seam::PlantInterfaces HardwarePlant::declaration(const seam::PlantLayout& layout) {
  return seam::PlantInterfaces::uniform("hardware", layout, seam::CommandInterface::ValveDuty, seam::JointSensor::Angle | seam::kLinePressures, {});
}

HardwarePlant::HardwarePlant(seam::PlantLayout layout, ChannelMap map, ChannelCalibration calibration, std::unique_ptr<Board> board,
                             HardwarePlantOptions o)
    : seam::Plant(declaration(layout), seam::Clock::from_period(o.period)),
      map_(std::move(map)),
      cal_(std::move(calibration)),
      board_(std::move(board)),
      o_(std::move(o)),
      monitor_(map_, cal_, o_.plausibility),
      guard_(o_.guard),
      timer_(o_.period, o_.expected_cycles) {
  const auto& lay = this->layout();
  if (board_->outputs() < map_.outputs || board_->inputs() < map_.inputs)
    throw InputError(SourceLoc{map_.file.string()}, "", fmt::format("the channel map uses {} outputs and {} inputs but the board ({}) has {} and {}", map_.outputs,
                                                                     map_.inputs, board_->describe(), board_->outputs(), board_->inputs()));
  if (cal_.joint_count() != lay.joint_count()) throw RunError("the calibration and the layout have different joint counts");
  counts_.assign(static_cast<std::size_t>(board_->inputs()), 0);
  scan_ = counts_;
  wire_.assign(static_cast<std::size_t>(board_->outputs()), 0);
  angles_.assign(static_cast<std::size_t>(lay.joint_count()), kNaN);
  pressures_.assign(static_cast<std::size_t>(2 * lay.joint_count()), kNaN);
  requested_.assign(static_cast<std::size_t>(lay.valve_count()), 0);
  sent_ = requested_;
  closed_ = requested_;
  outgoing_ = requested_;
  set_safe_mode(o_.safe_mode);
  clock_gettime(CLOCK_MONOTONIC, &epoch_);
}

std::string HardwarePlant::open() {
  board_->open(o_.connect_timeout);
  const std::string warning = enter_realtime(o_.fifo, o_.priority, o_.lock_memory);
  // No command yet: the board holds its outputs closed until the run's first write, and its
  // watchdog starts with that command, not with whatever the task does before its first tick.
  const auto deadline = std::chrono::steady_clock::now() + o_.connect_timeout;
  while (!have_scan_) {
    if (board_->wait_inputs(scan_, last_, deadline)) {
      take_scan(true);
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline)
      throw RunError(fmt::format("the board ({}) answered but sent no sensor frame within {} ms", board_->describe(), o_.connect_timeout.count()));
  }
  // Plausibility of the first scan is checked by the first cycle, inside the run.
  timer_.start();
  return warning;
}

double HardwarePlant::seconds_since_scan() const { return have_scan_ ? timer_.since(last_scan_) : std::numeric_limits<double>::infinity(); }

bool HardwarePlant::take_scan(bool already_polled) {
  if (!already_polled && !board_->poll_inputs(scan_, last_)) return false;
  // The board numbers its frames: a jump is frames that never arrived or were overtaken.
  if (last_sequence_ != 0 && last_.sequence > last_sequence_ + 1) missed_ += last_.sequence - last_sequence_ - 1;
  last_sequence_ = last_.sequence;
  std::copy(scan_.begin(), scan_.end(), counts_.begin());
  clock_gettime(CLOCK_MONOTONIC, &last_scan_);
  have_scan_ = true;
  ++scans_;
  // Plausibility times run from the plant's construction, before and through the run alike.
  if (std::string implausible = monitor_.check(counts_, timer_.since(epoch_)); pending_.empty() && o_.stop_on_implausible) pending_ = std::move(implausible);
  if (pending_.empty() && (last_.status & kBoardEstop)) pending_ = "the board reports its emergency stop";
  if (pending_.empty() && (last_.status & kBoardWatchdog))
    pending_ = "the board's own watchdog tripped (it received no valid command in time) and put its valves in the safe state";
  for (int j = 0; j < cal_.joint_count(); ++j) {
    angles_[static_cast<std::size_t>(j)] = monitor_.fused_angle(j, counts_);
    const auto& jc = map_.joints[static_cast<std::size_t>(j)];
    for (int m = 0; m < 2; ++m)
      pressures_[static_cast<std::size_t>(2 * j + m)] = cal_.pressure(2 * j + m, counts_[static_cast<std::size_t>(jc.pressure[static_cast<std::size_t>(m)])]);
  }
  return true;
}

void HardwarePlant::do_read(seam::Sensors& out) {
  if (!have_scan_) return;  // a dropout: nothing measured yet
  for (int j = 0; j < out.joint_count(); ++j) {
    auto& js = out.joint(j);
    js.angle = angles_[static_cast<std::size_t>(j)];
    js.flexor_pressure = pressures_[static_cast<std::size_t>(2 * j)];
    js.extensor_pressure = pressures_[static_cast<std::size_t>(2 * j + 1)];
  }
}

void HardwarePlant::do_write(const seam::Commands& cmd) {
  for (int j = 0; j < cmd.joint_count(); ++j)
    for (int k = 0; k < seam::kValvesPerJoint; ++k) requested_[static_cast<std::size_t>(j * seam::kValvesPerJoint + k)] = cmd.joint(j).duty[static_cast<std::size_t>(k)];
  guard_.apply(requested_, angles_, pressures_, sent_);
  send(o_.dry_run ? closed_ : sent_, false);
  if (o_.dry_run) guard_.sent(sent_);  // the log shows what would have gone out; the rate limit follows it
}

void HardwarePlant::send(std::span<const double> duties, bool estop) {
  // Every path to the wire passes the interlock, on a copy: the caller's duties stay as logged.
  std::copy(duties.begin(), duties.end(), outgoing_.begin());
  interlock(outgoing_);
  for (std::size_t v = 0; v < map_.output_of_valve.size(); ++v)
    wire_[static_cast<std::size_t>(map_.output_of_valve[v])] = static_cast<std::uint16_t>(std::lround(outgoing_[v] * kDutyFull));
  board_->send_outputs(wire_, estop);
}

seam::Ticks HardwarePlant::do_advance(seam::Ticks n) {
  // The loop's deadlines start with the run, not at open(): what a task does between opening the
  // plant and its first control tick is not a missed cycle.
  if (!loop_started_) timer_.start(), loop_started_ = true;
  for (seam::Ticks i = 0; i < n; ++i) {
    timer_.wait_next();
    take_scan();
    if (!pending_.empty()) {
      raise_fault(seam::FaultKind::Hardware, -1, pending_);
      return i;
    }
    if (const double gap = seconds_since_scan(); gap > o_.watchdog) {
      raise_fault(seam::FaultKind::Hardware, -1,
                  fmt::format("watchdog: no valid sensor frame from the board ({}) for {:.0f} ms (hardware.safety.watchdog {:.0f} ms); {} frames dropped so far",
                              board_->describe(), gap * 1e3, o_.watchdog * 1e3, board_->counters().dropped()));
      return i;
    }
  }
  return n;
}

void HardwarePlant::do_safe_state(seam::SafeStateMode mode) {
  std::vector<double> safe(closed_.size(), 0.0);
  if (mode == seam::SafeStateMode::Vent)
    for (std::size_t v = 1; v < safe.size(); v += 2) safe[v] = 1.0;  // every outlet open
  // Repeated: a single lost frame must not leave the valves where they were.
  for (int k = 0; k < 3; ++k) send(safe, true);
  guard_.sent(safe);
  std::copy(safe.begin(), safe.end(), sent_.begin());
}

void HardwarePlant::do_reset() {
  // The real robot cannot go back to tick 0; only the fault latch is cleared (Plant::reset).
  pending_.clear();
}

}  // namespace blaberus::hardware
