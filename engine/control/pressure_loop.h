#pragma once
// A pressure loop per line: from a line-pressure demand to that line's inlet and outlet duties on
// the measured line pressure (what Robot V's 48 pressure sensors give).
//
//   feed-forward: the valve model's inverse. The rate the line should move at, the error closed in
//     `time_constant` plus the demand's own rate, and the air the chamber's volume change at the
//     measured joint rate needs, give a mass flow (polytropic chamber: dp/dt = n R T mdot / V -
//     n p Vdot / V). Divided by the flow of a fully open inlet (from the supply) or outlet (to the
//     atmosphere) at the measured pressure, that is the valve's open fraction of its period, which
//     pneumatics::duty_for_effective turns into a PWM command through the opening and closing delays.
//   feedback: `feedback` * error / `band` added to it.
// The error's sign picks the inlet or the outlet, never both (the interlock below every controller
// never sees a conflict from this loop); inside `deadband` both stay closed, so a line at its demand
// does not chatter on the valves' smallest openings. Both act on the pressure `lead` ahead (the
// reading plus lead times its rate), so a switching valve closed at the demand does not overshoot
// it by what flows during its closing delay.
#include <array>

#include "pneumatics/pneumatic_model.h"

namespace blaberus::control {

struct PressureLoopSettings {
  double time_constant = 0.01;  // [s] in which the feed-forward closes an error
  double feedback = 0.5;        // duty added per `band` of error
  double band = 20e3;           // [Pa]
  double deadband = 1.5e3;      // [Pa]
  bool feed_forward = true;
  // The loop acts on the pressure predicted this far ahead from the measured rate: a valve told to
  // close keeps flowing for its closing delay. Negative: the valves' closing delay.
  double lead = -1;  // [s]
  // Switching valves: a valve that opens at all stays open for at least its closing delay, so the
  // smallest pulse moves the line by its full-flow rate times that delay. The loop opens a valve
  // only when that pulse lands nearer the demand than no pulse (|error| > half the pulse), unless
  // the line is already moving the error's way at a quarter of the full rate (its valve is open).
  bool minimum_pulse = false;
};

// A line as the controller sees it this tick: its measured pressure, and its volume and volume rate
// from the measured joint angles and their estimated rates through the muscle model.
struct LineReading {
  double pressure = 0;     // [Pa, absolute]
  double volume = 0;       // [m^3]
  double volume_rate = 0;  // [m^3/s]
  double pressure_rate = 0;  // [Pa/s], from successive readings
};

class PressureLoop {
 public:
  // `pm` must outlive the loop (its flow law, valve timing, supply and gas are read each tick).
  PressureLoop(const pneumatics::PneumaticModel& pm, PressureLoopSettings s);

  // Inlet and outlet duties for one line. demand [Pa, absolute], demand_rate [Pa/s].
  std::array<double, 2> duties(double demand, double demand_rate, const LineReading& line) const;

  // The open fraction (before the PWM inverse) the feed-forward asks of the inlet (> 0) or the
  // outlet (< 0); unclamped, for the tests.
  double feed_forward(double demand, double demand_rate, const LineReading& line) const;

  const PressureLoopSettings& settings() const { return s_; }

 private:
  const pneumatics::PneumaticModel* pm_;
  PressureLoopSettings s_;
};

}  // namespace blaberus::control
