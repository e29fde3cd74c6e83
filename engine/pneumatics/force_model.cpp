#include "pneumatics/force_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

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
  m.cos2_alpha0 = std::cos(m.alpha0) * std::cos(m.alpha0);
  m.sin2_alpha0 = s * s;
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
  // Both models fall with contraction over the stroke: bisection is safe and exact enough.
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (model_force(m, kind, p_gauge, mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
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

double pressure_for_tension(const MuscleType& m, ForceModelKind kind, double tension, double h) {
  // Both models are affine in p: F = p * slope + offset (eq. 40 has no offset).
  double slope = 0.0, offset = 0.0;
  if (kind == ForceModelKind::TonduLopez) {
    slope = tondu_lopez_force(m, 1.0, h);
  } else {
    const auto& s = m.sarosi;
    h = std::max(h, s.h_min);
    const double ex = std::exp(s.c * h);
    slope = s.a * ex + s.d * h + s.e;
    offset = s.b * ex + s.f;
  }
  if (slope <= 0.0) return std::numeric_limits<double>::infinity();
  return std::max(0.0, (tension - offset) / slope);
}

double muscle_volume(const MuscleType& m, double l0, double h) {
  const double g = 1.0 - h;
  const double inner = std::max(1e-6, 1.0 - m.cos2_alpha0 * g * g);
  const double r2 = m.r0 * m.r0 * inner / m.sin2_alpha0;
  return std::numbers::pi * r2 * l0 * g;
}

}  // namespace blaberus::pneumatics
