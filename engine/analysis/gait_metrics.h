#pragma once
// Gait metrics from lift-off and touch-down events: per leg period, duty factor, stance length,
// steps per cycle of the right front leg and phase lag behind it, and when the legs settled
// into an alternating tripod (every leg lifts once per RF cycle within `threshold` cycles of
// its tripod phase, from then to the end of the run).
#include <optional>
#include <string>
#include <vector>

#include "gait/generator.h"

namespace blaberus::analysis {

struct LegMetrics {
  double period = 0;          // [s] mean time between lift-offs (second half of the run)
  double duty_factor = 0;     // stance time / period
  double stance_length = 0;   // [m] touch-down x - lift-off x
  double steps_per_cycle = 0; // lift-offs per RF cycle (second half of the run)
  double phase_lag = 0;       // [cycles] lift-off after RF's, mean over the second half, in [0, 1)
  int steps = 0;              // lift-offs in the run
};

struct GaitMetrics {
  std::vector<LegMetrics> legs;
  int rf_cycles = 0;                // complete RF cycles
  bool settled = false;             // a tripod held from some cycle to the end (at least 3 cycles)
  int settle_cycle = -1;            // index of the first RF cycle of that tail
  double settle_time = 0;           // [s] its start
  std::vector<bool> tripod_cycle;   // per RF cycle: all legs in tripod relation
};

// Ideal lift-off phase of a leg relative to RF in an alternating tripod.
double tripod_phase(int leg);

GaitMetrics gait_metrics(const std::vector<gait::GaitEvent>& events, int legs, double threshold, double end_time);

// Lift-off times of one leg.
std::vector<double> liftoffs(const std::vector<gait::GaitEvent>& events, int leg);

}  // namespace blaberus::analysis
