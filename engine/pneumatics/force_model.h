#pragma once
// Muscle force models of a Festo fluidic muscle, SI throughout: pressures in these functions are
// GAUGE pressures (the tube's pressure above ambient), contraction h = (l0 - l) / l0.
//   Tondu-Lopez (seed eq. 40): F = pi r0^2 p [a (1 - h)^2 - b]
//     (the seed prints (pi r0)^2; Tondu and Lopez's derivation, the seed's eqs. 38-39, gives
//     pi r0^2. A fit absorbs the factor.)
//   Sarosi (fitted):           F = (a p + b) exp(c h) + d p h + e p + f
// Both are affine in p: F = p A(h) + E(h) (force_terms()). The volume is derived from the law in
// use (virtual work, eq. 38: -p dV/dl = p A, so dV/dh = l0 A), and the pressure-independent E
// (Sarosi's b exp(c h) + f; eq. 40 has none) is an elastic element storing elastic_energy().
// So the air's gauge work equals the work of the tension on the load plus that stored energy.
// Except where Sarosi's muscle is slack with A > 0 (below its threshold pressure E < -p A): the
// tension is zero there while the volume still follows A, and the balance holds only with the
// law's own (negative) force; the slack muscle's volume would need its pressure, not its length.
// muscle_force() adds what a real muscle does around the model: tension only (a slack muscle
// pushes nothing), an end stop at the largest stretch, and optionally the seed's stiff-then-
// buckling resistance when it is pushed shorter than its free length (section 8.5.3).
#include <array>
#include <string>
#include <vector>

#include "dsl/pneumatics_config.h"

namespace blaberus::pneumatics {

using dsl::ForceModelKind;

struct SarosiCoefficients {
  double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0;  // SI: a, d, e in m^2; b, f in N
  double h_min = 0;  // evaluated at max(h, h_min): the form is fitted only above it
};

// A muscle type, compiled (SI).
struct MuscleType {
  std::string name;
  double r0 = 0.01;
  double alpha0 = 0.4;
  double a = 0, b = 0;  // eq. 40
  bool has_sarosi = false;
  SarosiCoefficients sarosi;
  double max_contraction = 0.2, max_stretch = 0.03;
  double stretch_stiffness = 2e5;
  bool buckling = false;
  double buckling_stiffness = 2e4, collapse_force = 40, residual = 0.1;
  double fitting_volume = 2e-6;
};

// From the robot file's description (a, b default to 3/tan^2(alpha0), 1/sin^2(alpha0)).
MuscleType make_muscle_type(const std::string& name, const dsl::MuscleTypeConfig& c);

double tondu_lopez_force(const MuscleType& m, double p_gauge, double h);
double sarosi_force(const SarosiCoefficients& s, double p_gauge, double h);
// The model itself, unlimited; negative where it predicts a push. Zero at p_gauge <= 0.
double model_force(const MuscleType& m, ForceModelKind kind, double p_gauge, double h);
// The contraction at which the model's force is zero at this pressure (the free length),
// within [-max_stretch, max_contraction]; 0 at p_gauge <= 0.
double free_contraction(const MuscleType& m, ForceModelKind kind, double p_gauge);
// Tension of the muscle [N]: >= 0, except the buckling option's (negative) push.
double muscle_force(const MuscleType& m, ForceModelKind kind, double p_gauge, double h);
// The gauge pressure at which the model gives `tension` at contraction h; +inf where no
// pressure does (the model's force does not grow with pressure there).
double pressure_for_tension(const MuscleType& m, ForceModelKind kind, double tension, double h);

// The law as F = p_gauge * area + offset at contraction h (Sarosi's exponential held below h_min
// as sarosi_force() holds it): area [m^2] multiplies the pressure, offset [N] does not.
struct ForceTerms {
  double area = 0, offset = 0;
};
ForceTerms force_terms(const MuscleType& m, ForceModelKind kind, double h);

// Inner volume of one muscle of rest length l0 at contraction h under force model `kind` [m^3],
// fittings excluded: V(h) = pi r0^2 l0 + l0 * integral from 0 to h of A+(h') dh', the tube's
// volume at rest plus what virtual work on the law's pressure term gives, so that
// -p dV/dl = p A wherever muscle_force() pulls with that term. A+ follows muscle_force():
// max(0, A) (no volume change where the term would push: the muscle is slack), A at the end stop
// below -max_stretch (the stop's spring is outside the air), zero beyond max_contraction. So V
// never falls as h grows. Far past the end stop it is floored at 1 % of the tube volume.
// With a, b defaulted from alpha0 the Tondu-Lopez volume is eq. 39's cylinder.
double muscle_volume(const MuscleType& m, ForceModelKind kind, double l0, double h);

// The same volume with the law's breakpoints found once per muscle type: where the area term
// changes sign (found by bisection, 50 and more evaluations of the law) and the integral up to
// each breakpoint. muscle_volume(m, volume_curve(m, kind), l0, h) is the function above; the
// chamber step keeps one curve per type (PneumaticModel::volume_curves) and pays one primitive.
struct VolumeCurve {
  ForceModelKind kind = ForceModelKind::TonduLopez;
  double tube_area = 0;   // pi r0^2
  double below_rate = 0;  // the integrand below the law's floor, knots.front()
  std::vector<double> knots;         // law floor, sign changes, extremum, max_contraction (ascending)
  std::vector<double> integral_at;   // integral of A+ from 0 to each knot (signed)
  std::vector<double> primitive_at;  // the area's antiderivative at each knot
  std::vector<char> positive;        // the area > 0 from this knot to the next
};
VolumeCurve volume_curve(const MuscleType& m, ForceModelKind kind);
double muscle_volume(const MuscleType& m, const VolumeCurve& curve, double l0, double h);
// Energy stored in the law's pressure-independent term [J], zero at h = 0: U = -l0 * integral of
// E dh' (dU = E dl), with the same clamps as the volume (E held at the end stop, none beyond
// max_contraction). Zero for Tondu-Lopez.
double elastic_energy(const MuscleType& m, ForceModelKind kind, double l0, double h);

}  // namespace blaberus::pneumatics
