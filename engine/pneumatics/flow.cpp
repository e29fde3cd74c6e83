#include "pneumatics/flow.h"

#include <cmath>

namespace blaberus::pneumatics {
namespace {
constexpr double kG = kGammaAir, kR = kGasConstantAir;
const double kCritical = std::pow(2.0 / (kG + 1.0), kG / (kG - 1.0));
const double kChokedCm = std::sqrt(kG / kR * std::pow(2.0 / (kG + 1.0), (kG + 1.0) / (kG - 1.0)));
const double kSubsonicScale = std::sqrt(2.0 * kG / (kR * (kG - 1.0)));
}  // namespace

double seed_critical_ratio() { return kCritical; }

double seed_mass_flow(double area_coefficient, double p_up, double p_down, double t_up) {
  if (p_up <= p_down || p_up <= 0.0) return 0.0;
  const double r = p_down / p_up;
  double cm = kChokedCm;
  if (r > kCritical) {
    // r^(2/g) - r^((g+1)/g) with one pow: x = r^(1/g).
    const double x = std::pow(r, 1.0 / kG);
    cm = kSubsonicScale * std::sqrt(std::max(0.0, x * x - r * x));
  }
  return area_coefficient * p_up * cm / std::sqrt(t_up);
}

double iso6358_mass_flow(double conductance, double b, double p_up, double p_down, double t_up) {
  if (p_up <= p_down || p_up <= 0.0) return 0.0;
  const double r = p_down / p_up;
  double q = conductance * kIsoRho0 * p_up * std::sqrt(kIsoT0 / t_up);
  if (r > b) {
    const double u = (r - b) / (1.0 - b);
    q *= std::sqrt(std::max(0.0, 1.0 - u * u));
  }
  return q;
}

double mass_flow(const FlowLaw& law, double p1, double t1, double p2, double t2) {
  const bool forward = p1 >= p2;
  const double pu = forward ? p1 : p2, pd = forward ? p2 : p1, tu = forward ? t1 : t2;
  const double q = law.kind == dsl::FlowModelKind::Seed ? seed_mass_flow(law.area_coefficient, pu, pd, tu)
                                                        : iso6358_mass_flow(law.conductance, law.critical_ratio, pu, pd, tu);
  return forward ? q : -q;
}

}  // namespace blaberus::pneumatics
