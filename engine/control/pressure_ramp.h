#pragma once
// The air ramps of a run on the real robot (hardware.pressurisation): per pressure line a demand
// that moves in a straight line from what the line reads when the ramp starts to its target, no
// line's demand changing faster than the rate limit (a line whose ramp would be steeper takes
// longer), and a proportional pressure loop from the demand to that line's valves on the measured
// line pressure. The error's sign picks the inlet or the outlet, never both; a line without a
// reading this tick has both its valves closed.
#include <cstdint>
#include <span>
#include <vector>

#include "seam/commands.h"
#include "seam/sensors.h"

namespace blaberus::control {

struct PressureRampSettings {
  double duration = 2;       // [s] for every line from its start to its target (unless max_rate is lower)
  double max_rate = 100e3;   // [Pa/s]
  double band = 20e3;        // [Pa]: the error at which a valve opens fully
  double control_dt = 1e-3;  // [s]
};

class PressureRamp {
 public:
  // target: per line (2 per joint: flexor, extensor) [Pa, absolute]. The start is what each line
  // reads at the first tick (`atmosphere` for a line without a reading then).
  PressureRamp(std::vector<double> target, double atmosphere, PressureRampSettings s);

  // One control tick: every joint's four duties.
  void operator()(const seam::Sensors& sensors, seam::Commands& cmd);

  std::span<const double> demands() const { return demand_; }  // [Pa, absolute] this tick
  std::span<const double> target() const { return target_; }
  double slope(int line) const { return slope_.at(static_cast<std::size_t>(line)); }  // [Pa/s], valid after the first tick
  double length() const;        // [s]: when the slowest line's demand reaches its target (after the first tick)
  double largest_step() const { return largest_step_; }  // [Pa]: the largest change of any line's demand between two ticks
  std::int64_t ticks() const { return tick_; }

 private:
  std::vector<double> target_, start_, slope_, demand_;
  double atmosphere_;
  PressureRampSettings s_;
  std::int64_t tick_ = 0;
  double largest_step_ = 0;
};

}  // namespace blaberus::control
