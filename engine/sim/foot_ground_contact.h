#pragma once
// The seed's ground model (its LinearGroundContactModel, chapter 3): a point foot meets the
// ground through a linear spring and a viscous damper along the surface normal, and through a
// tangential spring-damper to the point where it touched down while friction can hold it
// (stick), or Coulomb friction against the sliding velocity when it cannot (slip).
#include <Eigen/Core>

#include "common/errors.h"
#include "dsl/terrain_config.h"
#include "sim/terrain.h"

namespace blaberus::sim {

// What one foot's contact remembers between steps.
struct FootContactState {
  bool touching = false;
  bool stuck = false;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // where the foot touched down, or last slipped to
};

struct FootContactForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // on the foot, world frame [N]
  double normal = 0;                                 // its magnitude along the surface normal [N]
  bool touching = false;                             // below the surface (the force may still be 0)
  bool slipping = false;
};

// Foot position and velocity in world coordinates [m, m/s]; returns the ground's force on the
// foot [N] and updates `state`. Normal: k * penetration - b * normal velocity, never pulling.
// Tangential: -kt * (foot - anchor) - bt * sliding velocity while that stays within
// static_friction * normal; beyond it kinetic_friction * normal against the sliding velocity,
// with the anchor dragged along so that its spring alone would give the kinetic limit. A
// slipping foot sticks again once the stick force falls to the kinetic limit.
FootContactForce foot_contact(const dsl::GroundModelConfig& cfg, const Terrain& terrain, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& v, FootContactState& state);

// Throws InputError at `where` (key "dynamics.ground.<key>") for values no ground can have,
// such as a kinetic friction above the static one.
void validate_ground_model(const dsl::GroundModelConfig& cfg, const SourceLoc& where);

}  // namespace blaberus::sim
