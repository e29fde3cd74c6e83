#include "analysis/gait_metrics.h"

#include <cmath>
#include <numbers>

namespace blaberus::analysis {

double tripod_phase(int leg) { return (leg == 0 || leg == 2 || leg == 4) ? 0.0 : 0.5; }

std::vector<double> liftoffs(const std::vector<gait::GaitEvent>& events, int leg) {
  std::vector<double> out;
  for (const auto& e : events)
    if (e.leg == leg && e.liftoff) out.push_back(e.t);
  return out;
}

namespace {
double wrap_error(double phase, double ideal) {
  double d = phase - ideal;
  d -= std::round(d);
  return std::abs(d);
}
}  // namespace

GaitMetrics gait_metrics(const std::vector<gait::GaitEvent>& events, int legs, double threshold, double end_time) {
  GaitMetrics m;
  m.legs.resize(static_cast<std::size_t>(legs));
  const std::vector<double> rf = liftoffs(events, 0);
  m.rf_cycles = rf.size() >= 2 ? static_cast<int>(rf.size()) - 1 : 0;
  const double half = 0.5 * end_time;
  for (int l = 0; l < legs; ++l) {
    LegMetrics& lm = m.legs[static_cast<std::size_t>(l)];
    const auto lo = liftoffs(events, l);
    lm.steps = static_cast<int>(lo.size());
    double sum = 0;
    int n = 0;
    for (std::size_t k = 1; k < lo.size(); ++k)
      if (lo[k - 1] >= half) {
        sum += lo[k] - lo[k - 1];
        ++n;
      }
    lm.period = n ? sum / n : std::nan("");
    // Stance: touch-down to the next lift-off; its length in x.
    double st = 0, len = 0;
    int ns = 0;
    const gait::GaitEvent* down = nullptr;
    for (const auto& e : events) {
      if (e.leg != l) continue;
      if (!e.liftoff) down = &e;
      else if (down && down->t >= half) {
        st += e.t - down->t;
        len += down->x - e.x;
        ++ns;
      }
    }
    lm.duty_factor = ns && n ? (st / ns) / lm.period : std::nan("");
    lm.stance_length = ns ? len / ns : std::nan("");
    // Steps per RF cycle and phase lag (circular mean) over RF cycles in the second half.
    double cs = 0, sn = 0;
    int cycles = 0, count = 0;
    for (std::size_t k = 0; k + 1 < rf.size(); ++k) {
      if (rf[k] < half) continue;
      ++cycles;
      for (double t : lo)
        if (t >= rf[k] && t < rf[k + 1]) {
          ++count;
          const double ph = (t - rf[k]) / (rf[k + 1] - rf[k]);
          cs += std::cos(2 * std::numbers::pi * ph);
          sn += std::sin(2 * std::numbers::pi * ph);
        }
    }
    lm.steps_per_cycle = cycles ? static_cast<double>(count) / cycles : std::nan("");
    double lag = count ? std::atan2(sn, cs) / (2 * std::numbers::pi) : std::nan("");
    if (lag < 0) lag += 1.0;
    lm.phase_lag = lag;
  }
  // Tripod relation per RF cycle.
  for (std::size_t k = 0; k + 1 < rf.size(); ++k) {
    bool ok = true;
    for (int l = 1; l < legs && ok; ++l) {
      // The window of one cycle centred on the leg's ideal phase, so a leg lifting just before
      // RF counts in this cycle, not the previous one.
      const double period = rf[k + 1] - rf[k], ideal = tripod_phase(l);
      const double from = rf[k] + (ideal - 0.5) * period, to = from + period;
      int count = 0;
      double ph = 0;
      for (double t : liftoffs(events, l))
        if (t >= from && t < to) {
          ++count;
          ph = (t - rf[k]) / period;
        }
      ok = count == 1 && wrap_error(ph, ideal) <= threshold;
    }
    m.tripod_cycle.push_back(ok);
  }
  int first = static_cast<int>(m.tripod_cycle.size());
  while (first > 0 && m.tripod_cycle[static_cast<std::size_t>(first - 1)]) --first;
  const int tail = static_cast<int>(m.tripod_cycle.size()) - first;
  if (tail >= 3) {
    m.settled = true;
    m.settle_cycle = first;
    m.settle_time = rf[static_cast<std::size_t>(first)];
  }
  return m;
}

}  // namespace blaberus::analysis
