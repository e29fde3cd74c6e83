#include "pneumatics/valve.h"

#include <algorithm>
#include <cmath>

namespace blaberus::pneumatics {

double effective_duty(double duty, const ValveTiming& t) {
  if (duty <= 0.0) return 0.0;
  if (duty >= 1.0) return 1.0;
  const double on = duty * t.period;
  if (on <= t.open_delay) return 0.0;
  return std::min(1.0, (on - t.open_delay + t.close_delay) / t.period);
}

double duty_for_effective(double effective, const ValveTiming& t) {
  if (!(effective > 0.0)) return 0.0;
  if (effective >= 1.0) return 1.0;
  const double smallest = std::min(1.0, t.close_delay / t.period);
  const double just_open = std::min(1.0, (t.open_delay + 1e-9) / t.period);
  if (effective < smallest) return effective < 0.5 * smallest ? 0.0 : just_open;
  return std::clamp((effective * t.period + t.open_delay - t.close_delay) / t.period, just_open, 1.0);
}

bool pwm_command(double duty, double period, double t) {
  if (duty <= 0.0) return false;
  if (duty >= 1.0) return true;
  double phase = std::fmod(t, period);
  if (phase < 0.0) phase += period;
  return phase < duty * period;
}

void update_valve(ValveState& v, bool command, double t, const ValveTiming& timing) {
  if (command != v.accepted) {
    v.accepted = command;
    v.since = t;
  }
  // A small tolerance keeps a delay that is a whole number of substeps from slipping one step.
  const double waited = t - v.since + 1e-12;
  if (v.accepted && !v.open && waited >= timing.open_delay) v.open = true;
  if (!v.accepted && v.open && waited >= timing.close_delay) v.open = false;
}

}  // namespace blaberus::pneumatics
