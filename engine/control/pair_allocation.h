#pragma once
// Torque and stiffness through a joint's antagonistic pair. At the measured angles each line's
// torque on its joint is affine in its gauge pressure: with the force law written F = p A(h) + E(h)
// (pneumatics::force_terms) and eq. 44's lever per muscle,
//   tau(p_f, p_e) = a_f p_f + a_e p_e + c
// and so is the pair's restoring stiffness, by a central difference of the same terms in the angle,
//   K(p_f, p_e) = -dtau/dq = s_f p_f + s_e p_e + k.
// A demanded torque and stiffness are two linear equations in the two pressures; the box of what
// each line can hold (the tensioning reflex's minimum at the angle up to the supply, or a lower
// cap) bounds them. When the solution lies outside the box the torque comes first: the box's
// point on the torque line nearest the stiffness demand; when the torque line misses the box too,
// the corner that comes nearest the torque (the stiffness nearest among equals), the torque
// shortfall counted.
// A muscle crossing two joints is counted on the joint being allocated only; the model's affine law
// is used as it is (a slack muscle's zero tension is not modelled here).
#include <array>
#include <span>

#include "pneumatics/pneumatic_model.h"

namespace blaberus::control {

struct PairModel {
  std::array<double, 2> torque_per_pa{0, 0};     // a_f, a_e [N m / Pa]
  double torque_offset = 0;                      // c [N m]
  std::array<double, 2> stiffness_per_pa{0, 0};  // s_f, s_e [N m / rad / Pa]
  double stiffness_offset = 0;                   // k [N m / rad]
  double torque(double pf, double pe) const { return torque_per_pa[0] * pf + torque_per_pa[1] * pe + torque_offset; }
  double stiffness(double pf, double pe) const { return stiffness_per_pa[0] * pf + stiffness_per_pa[1] * pe + stiffness_offset; }
};

// The pair model of `joint` with every joint at `q` (model convention, the robot's joint vector).
PairModel pair_model(const pneumatics::PneumaticModel& pm, int joint, std::span<const double> q);

struct PairBox {
  std::array<double, 2> lo{0, 0}, hi{0, 0};  // [Pa, gauge] per line: flexor, extensor
};

struct PairAllocation {
  std::array<double, 2> gauge{0, 0};  // [Pa] flexor, extensor
  double torque = 0, stiffness = 0;   // what those pressures give
  bool torque_met = true;             // within torque_tolerance of the demand
  bool stiffness_met = true;          // within stiffness_tolerance
};

struct PairTolerance {
  double torque = 0.02;     // [N m]
  double stiffness = 0.05;  // [N m / rad]
};

PairAllocation allocate_pair(const PairModel& model, double torque, double stiffness, const PairBox& box, PairTolerance tol = {});

}  // namespace blaberus::control
