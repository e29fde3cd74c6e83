#pragma once
// The safety layer between any controller and the board's outputs: whatever the controller
// asks, a valve duty changes no faster than the configured rate, a joint beyond its soft limit
// gets no more air into the muscle that drives it further out, a line above the maximum
// pressure gets no more air at all, and - last, in interlock(), which every path to a board goes
// through, the safe state included - the inlet and outlet of one muscle are never open together.
//
// Duties are in the engine's valve order (seam::valve_index): per joint flexor inlet, flexor
// outlet, extensor inlet, extensor outlet, each in [0, 1].
#include <cstdint>
#include <span>
#include <vector>

namespace blaberus::hardware {

// Per muscle, when both its valves would open: the larger keeps the difference, the other
// closes (the net flow the controller asked for, with no short circuit from supply to exhaust).
// Values outside [0, 1] or not finite are clamped to 0..1 first (NaN to 0).
void interlock(std::span<double> duties);

struct JointLimit {
  double min = 0, max = 0;  // soft limits [rad]: the active ROM widened by the margin
  double flexion = 1;       // +1: the flexor turns the joint to larger angles
};

struct GuardSettings {
  std::vector<JointLimit> joints;
  double max_line_pressure = 0;  // [Pa, absolute]
  double max_step = 1;           // largest duty change per control cycle
};

struct GuardCounts {
  std::uint64_t rate_limited = 0;      // duty changes cut to the rate limit
  std::uint64_t soft_limited = 0;      // inlets held closed at a soft limit
  std::uint64_t pressure_limited = 0;  // inlets held closed above the maximum line pressure
};

class OutputGuard {
 public:
  explicit OutputGuard(GuardSettings settings);

  // desired, out: one duty per valve; angles [rad] per joint and line pressures [Pa, absolute]
  // per line (2 per joint), NaN where there is no reading (no limit applies then).
  void apply(std::span<const double> desired, std::span<const double> angles, std::span<const double> line_pressures, std::span<double> out);
  // Duties that were sent by another path (the safe state): the rate limit continues from them.
  void sent(std::span<const double> duties);
  // Off while the air first comes up (assemble/air_ramps.h): a joint resting on its stop beyond
  // the soft limit would otherwise never get the co-contraction air of the start pose. The rate
  // limit, the pressure limit and the interlock stay.
  void set_soft_limits(bool on) { soft_limits_ = on; }

  const GuardCounts& counts() const { return counts_; }
  // Per joint, whether the last apply() held one of its inlets closed (for the log).
  const std::vector<std::uint8_t>& limited() const { return limited_; }

 private:
  GuardSettings s_;
  std::vector<double> previous_;
  std::vector<std::uint8_t> limited_;
  GuardCounts counts_;
  bool soft_limits_ = true;
};

}  // namespace blaberus::hardware
