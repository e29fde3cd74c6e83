#pragma once
// Mass flow of air through an open valve. Pressures are ABSOLUTE [Pa], temperatures [K].
//   seed (eqs. 41-43): mdot = A_p C_q p_up C_m / sqrt(T_up), C_m choked below the critical
//     ratio and subsonic above. The seed writes the critical ratio as 0.528; the engine uses the
//     exact (2 / (gamma + 1))^(gamma / (gamma - 1)) = 0.5283 so the two branches meet.
//   ISO 6358: mdot = C rho0 p_up sqrt(T0 / T_up) [* sqrt(1 - ((r - b) / (1 - b))^2) above b].
#include "dsl/pneumatics_config.h"

namespace blaberus::pneumatics {

inline constexpr double kGasConstantAir = 287.05;  // J/(kg K); the seed's 53.34 ft lbf/(lbm R)
inline constexpr double kGammaAir = 1.4;
inline constexpr double kIsoRho0 = 1.185;    // kg/m^3, ISO 6358 reference density
inline constexpr double kIsoT0 = 293.15;     // K

double seed_critical_ratio();

struct FlowLaw {
  dsl::FlowModelKind kind = dsl::FlowModelKind::Seed;
  double area_coefficient = 1.672e-6;  // A_p C_q [m^2]
  double conductance = 3.3e-9;         // ISO C [m^3/(s Pa)]
  double critical_ratio = 0.3;         // ISO b
};

// Flow from `up` to `down` with p_up >= p_down (0 when equal). [kg/s]
double seed_mass_flow(double area_coefficient, double p_up, double p_down, double t_up);
double iso6358_mass_flow(double conductance, double b, double p_up, double p_down, double t_up);

// Signed flow from side 1 to side 2 (negative when side 2 is at the higher pressure; then the
// upstream temperature is t2). [kg/s]
double mass_flow(const FlowLaw& law, double p1, double t1, double p2, double t2);

}  // namespace blaberus::pneumatics
