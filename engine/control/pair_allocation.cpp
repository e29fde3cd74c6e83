#include "control/pair_allocation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pneumatics/force_model.h"

namespace blaberus::control {
namespace {

// a, c of one line's torque on `joint` at q.
std::pair<double, double> line_terms(const pneumatics::PneumaticModel& pm, const pneumatics::PressureLine& line, int joint, const double* q) {
  double a = 0, c = 0;
  for (const auto& m : line.muscles) {
    double lever = 0;
    for (const auto& s : m.spans)
      if (s.joint == joint) lever += s.efficiency * s.mirror * s.shortening * s.moment_arm * std::cos(s.mirror * q[s.joint] - s.reference);
    const auto f = pneumatics::force_terms(pm.types[static_cast<std::size_t>(m.type)], pm.force_model, pneumatics::muscle_contraction(m, q));
    a += f.area * lever;
    c += f.offset * lever;
  }
  return {a, c};
}

}  // namespace

PairModel pair_model(const pneumatics::PneumaticModel& pm, int joint, std::span<const double> q) {
  constexpr double kDq = 1e-3;  // [rad]
  thread_local std::vector<double> qq;
  qq.assign(q.begin(), q.end());
  const auto j = static_cast<std::size_t>(joint);
  PairModel out;
  for (int role = 0; role < 2; ++role) {
    const auto& line = pm.lines[2 * j + static_cast<std::size_t>(role)];
    const auto [a, c] = line_terms(pm, line, joint, qq.data());
    qq[j] = q[j] + kDq;
    const auto [a_hi, c_hi] = line_terms(pm, line, joint, qq.data());
    qq[j] = q[j] - kDq;
    const auto [a_lo, c_lo] = line_terms(pm, line, joint, qq.data());
    qq[j] = q[j];
    out.torque_per_pa[static_cast<std::size_t>(role)] = a;
    out.torque_offset += c;
    out.stiffness_per_pa[static_cast<std::size_t>(role)] = -(a_hi - a_lo) / (2 * kDq);
    out.stiffness_offset += -(c_hi - c_lo) / (2 * kDq);
  }
  return out;
}

PairAllocation allocate_pair(const PairModel& m, double torque, double stiffness, const PairBox& box, PairTolerance tol) {
  const auto& a = m.torque_per_pa;
  const auto& s = m.stiffness_per_pa;
  const double bt = torque - m.torque_offset, bs = stiffness - m.stiffness_offset;
  const auto inside = [&](double pf, double pe) {
    constexpr double e = 1e-6;  // [Pa]
    return pf >= box.lo[0] - e && pf <= box.hi[0] + e && pe >= box.lo[1] - e && pe <= box.hi[1] + e;
  };
  const auto finish = [&](double pf, double pe) {
    PairAllocation r;
    r.gauge = {std::clamp(pf, box.lo[0], box.hi[0]), std::clamp(pe, box.lo[1], box.hi[1])};
    r.torque = m.torque(r.gauge[0], r.gauge[1]);
    r.stiffness = m.stiffness(r.gauge[0], r.gauge[1]);
    r.torque_met = std::abs(r.torque - torque) <= tol.torque;
    r.stiffness_met = std::abs(r.stiffness - stiffness) <= tol.stiffness;
    return r;
  };
  // Both demands at once.
  const double det = a[0] * s[1] - a[1] * s[0];
  if (std::abs(det) > 1e-30) {
    const double pf = (bt * s[1] - a[1] * bs) / det, pe = (a[0] * bs - bt * s[0]) / det;
    if (inside(pf, pe)) return finish(pf, pe);
  }
  // Torque first: the torque line a_f pf + a_e pe = bt inside the box, parameterised by the line
  // whose coefficient is larger (the other follows from it).
  const int u = std::abs(a[0]) >= std::abs(a[1]) ? 0 : 1, w = 1 - u;
  if (std::abs(a[static_cast<std::size_t>(u)]) > 0.0) {
    const auto uu = static_cast<std::size_t>(u), ww = static_cast<std::size_t>(w);
    // p_u = (bt - a_w p_w) / a_u: the range of p_w that keeps p_u inside its bounds.
    double w_lo = box.lo[ww], w_hi = box.hi[ww];
    if (std::abs(a[ww]) > 0.0) {
      const double e1 = (bt - a[uu] * box.lo[uu]) / a[ww], e2 = (bt - a[uu] * box.hi[uu]) / a[ww];
      w_lo = std::max(w_lo, std::min(e1, e2));
      w_hi = std::min(w_hi, std::max(e1, e2));
    } else {
      const double pu = bt / a[uu];
      if (pu < box.lo[uu] || pu > box.hi[uu]) w_hi = w_lo - 1.0;  // the line misses the box
    }
    if (w_lo <= w_hi) {
      // Along the line K is linear in p_w: its slope and the p_w that meets the stiffness demand.
      const double dk = s[ww] - s[uu] * a[ww] / a[uu];
      const double k0 = m.stiffness_offset + s[uu] * bt / a[uu];  // K at p_w = 0
      double pw = std::abs(dk) > 1e-30 ? (stiffness - k0) / dk : 0.5 * (w_lo + w_hi);
      pw = std::clamp(pw, w_lo, w_hi);
      const double pu = (bt - a[ww] * pw) / a[uu];
      return u == 0 ? finish(pu, pw) : finish(pw, pu);
    }
  }
  // The torque cannot be met: the corner nearest it, then nearest the stiffness.
  double best_pf = box.lo[0], best_pe = box.lo[1];
  double best_t = std::numeric_limits<double>::infinity(), best_k = best_t;
  for (double pf : {box.lo[0], box.hi[0]})
    for (double pe : {box.lo[1], box.hi[1]}) {
      const double et = std::abs(m.torque(pf, pe) - torque), ek = std::abs(m.stiffness(pf, pe) - stiffness);
      if (et < best_t - 1e-12 || (et <= best_t + 1e-12 && ek < best_k)) best_pf = pf, best_pe = pe, best_t = et, best_k = ek;
    }
  return finish(best_pf, best_pe);
}

}  // namespace blaberus::control
