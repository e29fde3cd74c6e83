#pragma once
// Muscle force models of a Festo fluidic muscle, SI throughout: pressures in these functions are
// GAUGE pressures (the tube's pressure above ambient), contraction h = (l0 - l) / l0.
//   Tondu-Lopez (seed eq. 40): F = pi r0^2 p [a (1 - h)^2 - b]
//     (the seed prints (pi r0)^2; Tondu and Lopez's derivation, the seed's eqs. 38-39, gives
//     pi r0^2, which is also -p dV/dl of muscle_volume() below. A fit absorbs the factor.)
//   Sarosi (fitted):           F = (a p + b) exp(c h) + d p h + e p + f
// muscle_force() adds what a real muscle does around the model: tension only (a slack muscle
// pushes nothing), an end stop at the largest stretch, and optionally the seed's stiff-then-
// buckling resistance when it is pushed shorter than its free length (section 8.5.3).
#include <array>
#include <string>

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
  double cos2_alpha0 = 0, sin2_alpha0 = 1;  // cached for muscle_volume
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

// Inner volume of one muscle of rest length l0 at contraction h (eq. 39 geometry: a cylinder of
// radius r(h) and length l0 (1 - h)) [m^3], fittings excluded.
double muscle_volume(const MuscleType& m, double l0, double h);

}  // namespace blaberus::pneumatics
