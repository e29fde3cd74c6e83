#pragma once
// Robot V through its I/O board, behind the same seam as the simulators: it accepts valve duties
// on every joint and measures joint angles (the two flexible sensors of a joint, fused) and line
// pressures; it has no velocity sensors and no foot sensors. One control period per advance():
// the loop sleeps to an absolute deadline, takes the newest sensor scan the board sent, and
// checks the watchdog and every channel's plausibility; any failure puts the valves in the safe
// state (seam::RunLoop does it when the fault is raised) and ends the run with a message that
// names the cause.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "link/board.h"
#include "link/wire.h"
#include "plant/calibration.h"
#include "plant/channel_map.h"
#include "plant/input_monitor.h"
#include "plant/loop_timer.h"
#include "plant/output_guard.h"
#include "seam/plant.h"

namespace blaberus::hardware {

struct HardwarePlantOptions {
  double period = 1e-3;        // control period [s]
  double watchdog = 0.05;      // [s] without a valid sensor scan
  std::chrono::milliseconds connect_timeout{1000};
  bool dry_run = false;        // every output held closed; what would be sent is kept for the log
  // false for the bring-up tools (hw check, hw monitor): an implausible channel is flagged in
  // monitor().flags() and shown, not a fault that ends the session.
  bool stop_on_implausible = true;
  bool fifo = true, lock_memory = true;
  int priority = 80;
  std::size_t expected_cycles = 100000;  // sizes the timing buffers
  seam::SafeStateMode safe_mode = seam::SafeStateMode::HoldAir;
  GuardSettings guard;
  PlausibilitySettings plausibility;
};

// Status bits of a sensor frame (hardware/PROTOCOL.md, link/wire.h).
inline constexpr std::uint16_t kBoardSafeState = wire::kStatusSafeState, kBoardWatchdog = wire::kStatusWatchdogTripped,
                               kBoardEstop = wire::kStatusEstop;

class HardwarePlant final : public seam::Plant {
 public:
  // `board` is not opened yet; open() does it. Throws InputError when the map does not fit the
  // board's declared channel counts.
  HardwarePlant(seam::PlantLayout layout, ChannelMap map, ChannelCalibration calibration, std::unique_ptr<Board> board, HardwarePlantOptions o);

  static seam::PlantInterfaces declaration(const seam::PlantLayout& layout);

  // Opens the board, enters real-time scheduling (returns its warning, or ""), starts the loop
  // clock and waits for the first sensor scan. RunError when the board does not answer.
  std::string open();

  // For the log and the report.
  const ChannelMap& channel_map() const { return map_; }
  const ChannelCalibration& calibration() const { return cal_; }
  std::span<const std::uint16_t> counts() const { return counts_; }       // newest scan, per input channel
  std::span<const double> sent_duties() const { return sent_; }           // per engine valve, after the guard
  std::span<const double> requested_duties() const { return requested_; }  // per engine valve, from the controller
  std::span<const double> line_pressures() const { return pressures_; }     // newest scan [Pa, absolute], 2 per joint
  std::span<const double> angles() const { return angles_; }                // newest scan, fused [rad] per joint
  const InputMonitor& monitor() const { return monitor_; }
  const OutputGuard& guard() const { return guard_; }
  void set_soft_limits(bool on) { guard_.set_soft_limits(on); }
  LinkCounters link() const { return board_->counters(); }
  LoopTiming timing() const { return timer_.timing(); }
  double seconds_since_scan() const;  // [s], wall time
  std::uint64_t scans() const { return scans_; }
  // Board frame numbers skipped between the scans taken: lost on the way, or superseded by a
  // newer one before the loop read it (LinkCounters::superseded says how many of those).
  std::uint64_t sequence_gaps() const { return missed_; }
  const Board& board() const { return *board_; }
  const HardwarePlantOptions& options() const { return o_; }

 protected:
  void do_read(seam::Sensors& out) override;
  void do_write(const seam::Commands& cmd) override;
  seam::Ticks do_advance(seam::Ticks n) override;
  void do_safe_state(seam::SafeStateMode mode) override;
  void do_reset() override;

 private:
  bool take_scan(bool already_polled = false);  // polls the board (unless the caller just did); on a new scan updates counts, angles, pressures and checks them
  void send(std::span<const double> duties, bool estop);

  ChannelMap map_;
  ChannelCalibration cal_;
  std::unique_ptr<Board> board_;
  HardwarePlantOptions o_;
  InputMonitor monitor_;
  OutputGuard guard_;
  LoopTimer timer_;
  std::vector<std::uint16_t> counts_, scan_, wire_;
  std::vector<double> angles_, pressures_, requested_, sent_, closed_, outgoing_;
  InputScan last_{};
  timespec last_scan_{};
  timespec epoch_{};  // construction: the plausibility checks' time zero
  bool have_scan_ = false, loop_started_ = false;
  std::uint64_t scans_ = 0, missed_ = 0, last_sequence_ = 0;
  std::string pending_;  // a plausibility or board problem found while polling
};

}  // namespace blaberus::hardware
