#pragma once
// How a sampled signal follows its demand: the step response (delay, 10-90 % rise, overshoot,
// final error) and the sinusoidal response (amplitude ratio and phase lag from a least-squares
// fit of sine and cosine at the demand's frequency), and the -3 dB frequency of a set of such
// points. Used by the pressure_step task; nothing here knows what the signal is.
#include <span>
#include <vector>

namespace blaberus::analysis {

struct StepResponse {
  double delay = 0;        // [s] from the step to 10 % of it
  double rise = 0;         // [s] 10 % to 90 % of the step
  double overshoot = 0;    // [% of the step] furthest past the new level, 0 if it never passes it
  double final_error = 0;  // new level minus the mean of the last tenth of the samples (signal units)
  bool reached = false;    // reached 90 % of the step (else delay/rise are NaN where not reached)
};

// `t` ascending, `y` as long; the step from `from` to `to` (either way) at `t_step`. Only samples
// at or after `t_step` count; the 10 % and 90 % crossings are interpolated linearly between samples.
StepResponse step_response(std::span<const double> t, std::span<const double> y, double t_step, double from, double to);

struct SineFit {
  double offset = 0, amplitude = 0;
  double phase = 0;  // [rad]: y ~ offset + amplitude sin(2 pi f t + phase)
};

// Least squares of y ~ c + a sin(2 pi f t) + b cos(2 pi f t) over the samples with t0 <= t < t1
// (whole periods for an unbiased fit). Throws std::invalid_argument with fewer than 3 samples there.
SineFit fit_sine(std::span<const double> t, std::span<const double> y, double frequency, double t0, double t1);

struct FrequencyPoint {
  double frequency = 0;  // [Hz]
  double ratio = 0;      // measured amplitude / demanded amplitude
  double phase_lag = 0;  // [rad], positive when the measurement lags, in (-pi, pi]
};

// The response at one frequency: both signals fitted over the same window.
FrequencyPoint frequency_point(std::span<const double> t, std::span<const double> demand, std::span<const double> y, double frequency, double t0,
                               double t1);

struct Bandwidth {
  enum class Where { Found, AboveHighest, BelowLowest, None };
  Where where = Where::None;  // None: no points
  double frequency = 0;       // [Hz] when Found: where the ratio first falls to -3 dB
};

// Points in ascending frequency. The first pair of neighbours whose ratio crosses -3 dB
// (20 log10 ratio) is interpolated linearly in dB against log frequency; a first point already
// at or below -3 dB is BelowLowest, none at or below it AboveHighest.
Bandwidth minus_3db(const std::vector<FrequencyPoint>& points);

double decibels(double ratio);

}  // namespace blaberus::analysis
