#include "seam/clock.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace blaberus::seam {

std::string format_duration(double s) {
  const double a = std::fabs(s);
  if (a >= 1.0 || a == 0.0) return fmt::format("{:.6g} s", s);
  if (a >= 1e-5) return fmt::format("{:.6g} ms", s * 1e3);  // 0.1 ms reads better than 100 us
  return fmt::format("{:.6g} us", s * 1e6);
}

std::int64_t Rate::count_in(Ticks begin, Ticks end) const {
  const Ticks first = next_at_or_after(begin);
  return first >= end ? 0 : (end - 1 - first) / period_ + 1;
}

Ticks Rate::next_at_or_after(Ticks t) const {
  Ticks r = t % period_;
  if (r < 0) r += period_;
  return r == 0 ? t : t + (period_ - r);
}

std::int64_t Rate::multiple_of(const Rate& finer) const {
  require_multiple_of(finer);
  return period_ / finer.period_;
}

void Rate::require_multiple_of(const Rate& finer) const {
  if (period_ % finer.period_ != 0)
    throw InputError(fmt::format("{} {} is not a multiple of the {} {}", what_, format_duration(period_s_),
                                 finer.what_, format_duration(finer.period_s_)));
}

Clock Clock::from_hz(double base_hz) {
  if (!std::isfinite(base_hz) || base_hz <= 0)
    throw InputError(fmt::format("base tick rate must be a positive frequency, got {} Hz", base_hz));
  return Clock(base_hz);
}

Clock Clock::from_period(double base_tick_seconds) {
  if (!std::isfinite(base_tick_seconds) || base_tick_seconds <= 0)
    throw InputError(fmt::format("base tick must be a positive duration, got {} s", base_tick_seconds));
  // Round a period that is the reciprocal of an integer frequency (0.1 ms -> 10 kHz) to it, so
  // seconds(t) stays exact for the common case.
  const double hz = 1.0 / base_tick_seconds;
  const double rounded = std::round(hz);
  return Clock(std::fabs(hz - rounded) <= 1e-9 * hz ? rounded : hz);
}

Ticks Clock::to_ticks(std::string_view what, double seconds, std::string_view shown, bool allow_zero) const {
  if (!std::isfinite(seconds) || seconds < 0 || (!allow_zero && seconds == 0))
    throw InputError(fmt::format("{} {} must be {}", what, shown, allow_zero ? "zero or positive" : "positive"));
  const double ratio = seconds * hz_;
  const double n = std::round(ratio);
  // Relative tolerance: 0.7e-3 * 1e4 is 7.000000000000001 in binary, and that is still 7 ticks.
  if (std::fabs(ratio - n) > 1e-9 * std::max(1.0, ratio) || (!allow_zero && n < 1))
    throw InputError(fmt::format("{} {} is not a multiple of the {} base tick", what, shown,
                                 format_duration(tick_seconds())));
  if (n > 9.0e15) throw InputError(fmt::format("{} {} is too long for the base tick", what, shown));
  return static_cast<Ticks>(n);
}

Ticks Clock::ticks(std::string_view what, double seconds) const {
  return to_ticks(what, seconds, format_duration(seconds), true);
}

Rate Clock::rate_from_period(std::string_view what, double period_seconds) const {
  const Ticks n = to_ticks(what, period_seconds, format_duration(period_seconds), false);
  return Rate(std::string(what), n, seconds(n));
}

Rate Clock::rate_from_hz(std::string_view what, double hz) const {
  if (!std::isfinite(hz) || hz <= 0) throw InputError(fmt::format("{} {} Hz must be positive", what, hz));
  const std::string shown = fmt::format("{:.6g} Hz (period {})", hz, format_duration(1.0 / hz));
  const Ticks n = to_ticks(what, 1.0 / hz, shown, false);
  return Rate(std::string(what), n, seconds(n));
}

Rate Clock::rate_from_ticks(std::string_view what, Ticks period) const {
  if (period < 1) throw InputError(fmt::format("{} must be at least one base tick, got {}", what, period));
  return Rate(std::string(what), period, seconds(period));
}

}  // namespace blaberus::seam
