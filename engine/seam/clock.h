#pragma once
// Simulated time. Everything counts integer ticks of one base rate (e.g. 10 kHz), and every
// other rate (physics substep, control, PWM period, 60 ms analysis windows) is an integer number
// of base ticks. That makes "does the PWM edge coincide with a control step" an exact integer
// question instead of a floating-point accident, and runs reproducible bit for bit.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace blaberus::seam {

using Ticks = std::int64_t;

// A point in simulated time: the tick count is the truth, seconds are for humans and physics.
struct Timestamp {
  Ticks ticks = 0;
  double seconds = 0.0;
};

class Clock;

// A periodic event in base ticks. `what` names the quantity in error messages ("control period").
class Rate {
 public:
  const std::string& what() const { return what_; }
  Ticks period() const { return period_; }        // base ticks per event, >= 1
  double period_seconds() const { return period_s_; }
  double hz() const { return 1.0 / period_s_; }

  bool fires_at(Ticks t) const { return t % period_ == 0; }  // events at 0, p, 2p, ...
  // Number of events with begin <= t < end.
  std::int64_t count_in(Ticks begin, Ticks end) const;
  Ticks next_at_or_after(Ticks t) const;

  // Throws InputError unless this rate's period is a whole number of `finer` periods
  // ("control period 1.5 ms is not a multiple of the physics substep 1 ms").
  void require_multiple_of(const Rate& finer) const;
  std::int64_t multiple_of(const Rate& finer) const;  // checked ratio

 private:
  friend class Clock;
  Rate(std::string what, Ticks period, double period_s)
      : what_(std::move(what)), period_(period), period_s_(period_s) {}
  std::string what_;
  Ticks period_ = 1;
  double period_s_ = 0.0;
};

// The base tick. Built from a frequency (exact for integer Hz, the usual case) or a period.
class Clock {
 public:
  // Throws InputError for a non-positive or non-finite value.
  static Clock from_hz(double base_hz);
  static Clock from_period(double base_tick_seconds);

  double base_hz() const { return hz_; }
  double tick_seconds() const { return 1.0 / hz_; }
  double seconds(Ticks t) const { return static_cast<double>(t) / hz_; }
  Timestamp stamp(Ticks t) const { return Timestamp{t, seconds(t)}; }

  // A span of time as ticks; InputError (naming `what`) when it is not a whole number of
  // base ticks or is negative. Used for run durations and fault-injection times.
  Ticks ticks(std::string_view what, double seconds) const;

  // Rates: InputError when the period is not a positive whole number of base ticks
  // ("control period 0.7 ms is not a multiple of the 0.1 ms base tick").
  Rate rate_from_period(std::string_view what, double period_seconds) const;
  Rate rate_from_hz(std::string_view what, double hz) const;
  Rate rate_from_ticks(std::string_view what, Ticks period) const;

 private:
  explicit Clock(double hz) : hz_(hz) {}
  Ticks to_ticks(std::string_view what, double seconds, std::string_view shown, bool allow_zero) const;
  double hz_;
};

// "0.7 ms", "1.2 s", "50 us": the unit a person would use, for messages.
std::string format_duration(double seconds);

}  // namespace blaberus::seam
