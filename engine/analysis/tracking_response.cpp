#include "analysis/tracking_response.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace blaberus::analysis {
namespace {

// The time the fraction of the step first reaches `level`, interpolated between the sample before
// and the one at or past it (NaN if never).
double crossing(std::span<const double> t, const std::vector<double>& frac, std::size_t first, double level) {
  for (std::size_t i = first; i < t.size(); ++i) {
    if (frac[i] < level) continue;
    if (i == first || frac[i] == frac[i - 1]) return t[i];
    return t[i - 1] + (level - frac[i - 1]) / (frac[i] - frac[i - 1]) * (t[i] - t[i - 1]);
  }
  return NAN;
}

double wrap(double a) {
  const double two_pi = 2 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

}  // namespace

StepResponse step_response(std::span<const double> t, std::span<const double> y, double t_step, double from, double to) {
  if (t.size() != y.size()) throw std::invalid_argument("step_response: t and y differ in length");
  if (from == to) throw std::invalid_argument("step_response: a step of zero size");
  StepResponse r;
  std::size_t first = 0;
  while (first < t.size() && t[first] < t_step) ++first;
  std::vector<double> frac(y.size(), 0.0);
  double peak = 0;
  for (std::size_t i = first; i < y.size(); ++i) {
    frac[i] = (y[i] - from) / (to - from);
    peak = std::max(peak, frac[i]);
  }
  const double t10 = crossing(t, frac, first, 0.1), t90 = crossing(t, frac, first, 0.9);
  r.reached = std::isfinite(t90);
  r.delay = t10 - t_step;
  r.rise = t90 - t10;
  r.overshoot = 100 * std::max(0.0, peak - 1.0);
  const std::size_t after = y.size() - first;
  if (after == 0) {
    r.final_error = NAN;
    return r;
  }
  const std::size_t tail = std::max<std::size_t>(1, after / 10);
  double sum = 0;
  for (std::size_t i = y.size() - tail; i < y.size(); ++i) sum += y[i];
  r.final_error = to - sum / static_cast<double>(tail);
  return r;
}

SineFit fit_sine(std::span<const double> t, std::span<const double> y, double frequency, double t0, double t1) {
  if (t.size() != y.size()) throw std::invalid_argument("fit_sine: t and y differ in length");
  const double w = 2 * std::numbers::pi * frequency;
  // Normal equations of [1 s c] x = y.
  double m[3][3] = {}, v[3] = {};
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] >= t1) continue;
    const double row[3] = {1.0, std::sin(w * t[i]), std::cos(w * t[i])};
    for (int a = 0; a < 3; ++a) {
      v[a] += row[a] * y[i];
      for (int b = 0; b < 3; ++b) m[a][b] += row[a] * row[b];
    }
    ++n;
  }
  if (n < 3) throw std::invalid_argument("fit_sine: fewer than 3 samples in the window");
  // Gaussian elimination with partial pivoting (3x3).
  int idx[3] = {0, 1, 2};
  for (int col = 0; col < 3; ++col) {
    int best = col;
    for (int r = col + 1; r < 3; ++r)
      if (std::abs(m[idx[r]][col]) > std::abs(m[idx[best]][col])) best = r;
    std::swap(idx[col], idx[best]);
    const double piv = m[idx[col]][col];
    if (piv == 0.0) throw std::invalid_argument("fit_sine: the samples do not determine a sine at this frequency");
    for (int r = col + 1; r < 3; ++r) {
      const double f = m[idx[r]][col] / piv;
      for (int c = col; c < 3; ++c) m[idx[r]][c] -= f * m[idx[col]][c];
      v[idx[r]] -= f * v[idx[col]];
    }
  }
  double x[3] = {};
  for (int col = 2; col >= 0; --col) {
    double s = v[idx[col]];
    for (int c = col + 1; c < 3; ++c) s -= m[idx[col]][c] * x[c];
    x[col] = s / m[idx[col]][col];
  }
  // a sin + b cos = A sin(w t + phi) with A cos(phi) = a, A sin(phi) = b.
  return {x[0], std::hypot(x[1], x[2]), std::atan2(x[2], x[1])};
}

FrequencyPoint frequency_point(std::span<const double> t, std::span<const double> demand, std::span<const double> y, double frequency, double t0,
                               double t1) {
  const SineFit d = fit_sine(t, demand, frequency, t0, t1), m = fit_sine(t, y, frequency, t0, t1);
  if (!(d.amplitude > 0)) throw std::invalid_argument("frequency_point: the demand has no component at this frequency");
  return {frequency, m.amplitude / d.amplitude, wrap(d.phase - m.phase)};
}

double decibels(double ratio) { return 20 * std::log10(ratio); }

Bandwidth minus_3db(const std::vector<FrequencyPoint>& points) {
  Bandwidth b;
  if (points.empty()) return b;
  const double level = -3.0;
  if (decibels(points.front().ratio) <= level) {
    b.where = Bandwidth::Where::BelowLowest;
    return b;
  }
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double d0 = decibels(points[i - 1].ratio), d1 = decibels(points[i].ratio);
    if (d1 > level) continue;
    const double l0 = std::log(points[i - 1].frequency), l1 = std::log(points[i].frequency);
    b.where = Bandwidth::Where::Found;
    b.frequency = std::exp(l0 + (level - d0) / (d1 - d0) * (l1 - l0));
    return b;
  }
  b.where = Bandwidth::Where::AboveHighest;
  return b;
}

}  // namespace blaberus::analysis
