#pragma once
// The seed's ground model (its LinearGroundContactModel, section 5.5): a point foot meets the
// ground through a linear spring and a viscous damper along the surface normal and through
// Coulomb friction. Here it is Bullet's compliant contact at each foot sphere
// (BulletWorldOptions::foot_stiffness and friends, sim/bullet_world.h): the solver turns k and c
// into the contact row's ERP and CFM, which makes the spring-damper force implicit in the step
// (backward Euler), so any damping is stable at the 1 ms step; friction is Bullet's Coulomb cone
// bounded by the solver's own normal force, one coefficient for sticking and sliding (Bullet has no
// separate kinetic one).
#include "common/errors.h"
#include "dsl/terrain_config.h"

namespace blaberus::sim {

// The ground model's numbers with their defaults filled in [SI].
struct SeedGround {
  double stiffness = 0;         // [N/m]
  double damping = 0;           // [N s/m]
  double friction = 0;
};

// `foot_friction` is the active foot's Coulomb coefficient, the friction default.
SeedGround seed_ground(const dsl::GroundModelConfig& cfg, double foot_friction);

// Throws InputError at `where` (key "dynamics.ground.<key>") for values no ground can have,
// such as a zero stiffness or a negative damping.
void validate_ground_model(const dsl::GroundModelConfig& cfg, double foot_friction, const SourceLoc& where);

}  // namespace blaberus::sim
