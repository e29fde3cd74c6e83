#include "pneumatics/force_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace blaberus::pneumatics {

MuscleType make_muscle_type(const std::string& name, const dsl::MuscleTypeConfig& c) {
  MuscleType m;
  m.name = name;
  m.r0 = c.r0.si;
  m.alpha0 = c.alpha0.si;
  const double t = std::tan(m.alpha0), s = std::sin(m.alpha0);
  m.a = c.a.value_or(3.0 / (t * t));
  m.b = c.b.value_or(1.0 / (s * s));
  if (c.sarosi) {
    m.has_sarosi = true;
    m.sarosi = {c.sarosi->a.si, c.sarosi->b.si, c.sarosi->c, c.sarosi->d.si, c.sarosi->e.si, c.sarosi->f.si, c.sarosi->min_contraction};
  }
  m.max_contraction = c.max_contraction;
  m.max_stretch = c.max_stretch;
  m.stretch_stiffness = c.stretch_stiffness.si;
  m.buckling = c.buckling.enabled;
  m.buckling_stiffness = c.buckling.stiffness.si;
  m.collapse_force = c.buckling.collapse_force.si;
  m.residual = c.buckling.residual;
  m.fitting_volume = c.fitting_volume.si;
  return m;
}

double tondu_lopez_force(const MuscleType& m, double p_gauge, double h) {
  const double g = 1.0 - h;
  return std::numbers::pi * m.r0 * m.r0 * p_gauge * (m.a * g * g - m.b);
}

double sarosi_force(const SarosiCoefficients& s, double p_gauge, double h) {
  h = std::max(h, s.h_min);
  return (s.a * p_gauge + s.b) * std::exp(s.c * h) + s.d * p_gauge * h + s.e * p_gauge + s.f;
}

double model_force(const MuscleType& m, ForceModelKind kind, double p_gauge, double h) {
  if (p_gauge <= 0.0) return 0.0;
  return kind == ForceModelKind::TonduLopez ? tondu_lopez_force(m, p_gauge, h) : sarosi_force(m.sarosi, p_gauge, h);
}

double free_contraction(const MuscleType& m, ForceModelKind kind, double p_gauge) {
  if (p_gauge <= 0.0) return 0.0;
  double lo = -m.max_stretch, hi = m.max_contraction;
  if (model_force(m, kind, p_gauge, lo) <= 0.0) return lo;
  if (model_force(m, kind, p_gauge, hi) > 0.0) return hi;
  if (kind == ForceModelKind::TonduLopez && m.a > 0.0) return std::clamp(1.0 - std::sqrt(m.b / m.a), lo, hi);
  if (kind != ForceModelKind::Sarosi) {  // eq. 40 without a closed form (a <= 0): bisection
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (model_force(m, kind, p_gauge, mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  // Sarosi falls with contraction over the stroke, so [lo, hi] brackets the root: Newton inside
  // the bracket (the law's slope is analytic), bisecting whenever a step would leave it. This
  // runs for every slack muscle at every substep, so it must not take 40 evaluations.
  const auto& s = m.sarosi;
  double h = 0.5 * (lo + hi);
  for (int i = 0; i < 60; ++i) {
    const double hh = std::max(h, s.h_min);
    const double ex = std::exp(s.c * hh);
    const double f = (s.a * p_gauge + s.b) * ex + s.d * p_gauge * hh + s.e * p_gauge + s.f;
    (f > 0.0 ? lo : hi) = h;
    const double slope = h > s.h_min ? (s.a * p_gauge + s.b) * s.c * ex + s.d * p_gauge : 0.0;
    double next = slope < 0.0 ? h - f / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - h) < 1e-13 || hi - lo < 1e-13) return next;
    h = next;
  }
  return h;
}

namespace {
// Pushed shorter than it would be free: slack (zero), or the stiff tube until it buckles.
double compression_force(const MuscleType& m, ForceModelKind kind, double p_gauge, double h) {
  if (!m.buckling) return 0.0;
  const double beyond = h - free_contraction(m, kind, p_gauge);
  if (beyond <= 0.0) return 0.0;
  const double push = m.buckling_stiffness * beyond;
  return push <= m.collapse_force ? -push : -m.residual * m.collapse_force;
}
}  // namespace

double muscle_force(const MuscleType& m, ForceModelKind kind, double p_gauge, double h) {
  if (h < -m.max_stretch) {
    // The braid is at its end stop: what the model gives there plus a stiff spring.
    return std::max(0.0, model_force(m, kind, p_gauge, -m.max_stretch)) + m.stretch_stiffness * (-m.max_stretch - h);
  }
  if (h > m.max_contraction) return compression_force(m, kind, p_gauge, h);
  const double f = model_force(m, kind, p_gauge, h);
  return f > 0.0 ? f : compression_force(m, kind, p_gauge, h);
}

ForceTerms force_terms(const MuscleType& m, ForceModelKind kind, double h) {
  if (kind == ForceModelKind::TonduLopez) return {tondu_lopez_force(m, 1.0, h), 0.0};
  const auto& s = m.sarosi;
  h = std::max(h, s.h_min);
  const double ex = std::exp(s.c * h);
  return {s.a * ex + s.d * h + s.e, s.b * ex + s.f};
}

double pressure_for_tension(const MuscleType& m, ForceModelKind kind, double tension, double h) {
  const auto [slope, offset] = force_terms(m, kind, h);
  if (slope <= 0.0) return std::numeric_limits<double>::infinity();
  return std::max(0.0, (tension - offset) / slope);
}

namespace {

// Where the law is evaluated: at the end stop below -max_stretch (muscle_force() does), and for
// Sarosi at h_min below it (sarosi_force() does). Beyond max_contraction it has no air term.
double law_floor(const MuscleType& m, ForceModelKind kind) {
  return kind == ForceModelKind::Sarosi ? std::max(-m.max_stretch, m.sarosi.h_min) : -m.max_stretch;
}

// Antiderivatives of the area (which == true) or the offset term over the law's smooth part.
double primitive(const MuscleType& m, ForceModelKind kind, bool area, double h) {
  if (kind == ForceModelKind::TonduLopez) {
    const double g = 1.0 - h;
    return area ? std::numbers::pi * m.r0 * m.r0 * (-m.a * g * g * g / 3.0 - m.b * h) : 0.0;
  }
  const auto& s = m.sarosi;
  const double ex = s.c != 0.0 ? std::expm1(s.c * h) / s.c : h;  // integral of exp(c h), 0 at h = 0
  return area ? s.a * ex + 0.5 * s.d * h * h + s.e * h : s.b * ex + s.f * h;
}

// Where the area term has its extremum (it is monotonic on either side): eq. 40's at h = 1,
// Sarosi's where a c exp(c h) + d = 0; +inf where there is none.
double area_extremum(const MuscleType& m, ForceModelKind kind) {
  if (kind == ForceModelKind::TonduLopez) return 1.0;
  const auto& s = m.sarosi;
  const double r = s.a * s.c != 0.0 ? -s.d / (s.a * s.c) : -1.0;
  return r > 0.0 ? std::log(r) / s.c : std::numeric_limits<double>::infinity();
}

// Where the area changes sign inside [x0, x1], on a piece where it is smooth and monotonic and
// its signs at the ends differ: bisection to adjacent doubles.
double area_root(const MuscleType& m, ForceModelKind kind, double x0, double x1) {
  const bool positive_at_x0 = force_terms(m, kind, x0).area > 0.0;
  double lo = x0, hi = x1;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    ((force_terms(m, kind, mid).area > 0.0) == positive_at_x0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Integral of max(0, area) over [x0, x1] (x0 <= x1) where the area is smooth and monotonic:
// closed form, the sign change found by bisection.
double positive_area_monotonic(const MuscleType& m, ForceModelKind kind, double x0, double x1) {
  const double a0 = force_terms(m, kind, x0).area, a1 = force_terms(m, kind, x1).area;
  if (a0 <= 0.0 && a1 <= 0.0) return 0.0;
  if (a0 > 0.0 && a1 > 0.0) return primitive(m, kind, true, x1) - primitive(m, kind, true, x0);
  const double root = area_root(m, kind, x0, x1);
  return a0 > 0.0 ? primitive(m, kind, true, root) - primitive(m, kind, true, x0)
                  : primitive(m, kind, true, x1) - primitive(m, kind, true, root);
}

// Integral over [x0, x1] (x0 <= x1) of the term muscle_force() applies: the area's positive part
// (area == true) or the offset, each held at law_floor() below it and zero beyond max_contraction.
double term_integral(const MuscleType& m, ForceModelKind kind, bool area, double x0, double x1) {
  const double lo = law_floor(m, kind), hi = m.max_contraction;
  double sum = 0.0;
  if (x0 < lo) {  // constant below the floor
    const auto t = force_terms(m, kind, lo);
    sum += (area ? std::max(0.0, t.area) : t.offset) * (std::min(x1, lo) - x0);
  }
  const double u = std::max(x0, lo), v = std::min(x1, hi);
  if (u < v) {
    if (!area) {
      sum += primitive(m, kind, false, v) - primitive(m, kind, false, u);
    } else {
      const double e = area_extremum(m, kind);
      if (e > u && e < v) sum += positive_area_monotonic(m, kind, u, e) + positive_area_monotonic(m, kind, e, v);
      else sum += positive_area_monotonic(m, kind, u, v);
    }
  }
  return sum;
}

double signed_term_integral(const MuscleType& m, ForceModelKind kind, bool area, double h) {
  return h >= 0.0 ? term_integral(m, kind, area, 0.0, h) : -term_integral(m, kind, area, h, 0.0);
}

}  // namespace

VolumeCurve volume_curve(const MuscleType& m, ForceModelKind kind) {
  VolumeCurve c;
  c.kind = kind;
  c.tube_area = std::numbers::pi * m.r0 * m.r0;
  const double lo = law_floor(m, kind), hi = m.max_contraction;
  c.below_rate = std::max(0.0, force_terms(m, kind, lo).area);
  c.knots = {lo};
  if (lo < hi) {
    // The area is monotonic on either side of its extremum, so each side changes sign at most once.
    std::vector<double> ends = {lo};
    if (const double e = area_extremum(m, kind); e > lo && e < hi) ends.push_back(e);
    ends.push_back(hi);
    for (std::size_t i = 0; i + 1 < ends.size(); ++i) {
      if ((force_terms(m, kind, ends[i]).area > 0.0) != (force_terms(m, kind, ends[i + 1]).area > 0.0))
        c.knots.push_back(area_root(m, kind, ends[i], ends[i + 1]));
      c.knots.push_back(ends[i + 1]);
    }
  }
  for (std::size_t k = 0; k < c.knots.size(); ++k) {
    const double x = c.knots[k];
    c.integral_at.push_back(signed_term_integral(m, kind, true, x));
    c.primitive_at.push_back(primitive(m, kind, true, x));
    const double next = k + 1 < c.knots.size() ? c.knots[k + 1] : x;
    c.positive.push_back(force_terms(m, kind, 0.5 * (x + next)).area > 0.0 ? 1 : 0);
  }
  return c;
}

double muscle_volume(const MuscleType& m, const VolumeCurve& c, double l0, double h) {
  // V_ref: the unstretched tube, pi r0^2 l0, at h = 0 (where eq. 39's cylinder has it too).
  const double tube = c.tube_area * l0;
  double integral;
  if (h <= c.knots.front()) {
    integral = c.integral_at.front() - c.below_rate * (c.knots.front() - h);
  } else if (h >= c.knots.back()) {
    integral = c.integral_at.back();
  } else {
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(c.knots.begin(), c.knots.end(), h) - c.knots.begin()) - 1;
    integral = c.integral_at[k] + (c.positive[k] ? primitive(m, c.kind, true, h) - c.primitive_at[k] : 0.0);
  }
  return std::max(0.01 * tube, tube + l0 * integral);
}

double muscle_volume(const MuscleType& m, ForceModelKind kind, double l0, double h) {
  return muscle_volume(m, volume_curve(m, kind), l0, h);
}

double elastic_energy(const MuscleType& m, ForceModelKind kind, double l0, double h) {
  if (kind == ForceModelKind::TonduLopez) return 0.0;
  return -l0 * signed_term_integral(m, kind, false, h);
}

}  // namespace blaberus::pneumatics
