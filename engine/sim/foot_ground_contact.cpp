#include "sim/foot_ground_contact.h"

#include <fmt/format.h>

#include <cmath>

namespace blaberus::sim {

FootContactForce foot_contact(const dsl::GroundModelConfig& cfg, const Terrain& terrain, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& v, FootContactState& state) {
  FootContactForce out;
  const Eigen::Vector3d n = terrain.normal(p.x(), p.y());
  // Depth below the ground's tangent plane at (x, y): on a slope the vertical gap overstates it.
  const double depth = n.z() * (terrain.height(p.x(), p.y()) - p.z());
  if (!(depth > 0)) {
    state.touching = false;
    state.stuck = false;
    return out;
  }
  const Eigen::Vector3d surface = p + depth * n;  // the foot's point on the ground
  if (!state.touching) {
    state.touching = true;
    state.stuck = true;
    state.anchor = surface;
  }
  out.touching = true;

  const double vn = n.dot(v);
  out.normal = std::max(0.0, cfg.stiffness.si * depth - cfg.damping.si * vn);  // the ground pushes, never pulls
  const Eigen::Vector3d v_t = v - vn * n;
  const Eigen::Vector3d off = surface - state.anchor;
  const Eigen::Vector3d e_t = off - n.dot(off) * n;  // the anchor may lie on another tangent plane

  const Eigen::Vector3d stick = -cfg.tangential_stiffness.si * e_t - cfg.tangential_damping.si * v_t;
  const double kinetic = cfg.kinetic_friction * out.normal;
  // A slipping foot sticks again only once the stick force is back within the kinetic limit,
  // not the static one: that hysteresis lets it slide steadily instead of chattering.
  const double limit = state.stuck ? cfg.static_friction * out.normal : kinetic;
  Eigen::Vector3d tangential;
  // The relative slack lets a foot that stopped exactly at the limit stick despite rounding.
  if (stick.norm() <= limit * (1 + 1e-12)) {
    tangential = stick;
    state.stuck = true;
  } else {
    const double speed = v_t.norm();
    const Eigen::Vector3d slide = speed > 1e-9 ? Eigen::Vector3d(v_t / speed) : Eigen::Vector3d(-stick.normalized());
    tangential = -kinetic * slide;
    const double stretch = e_t.norm();
    const Eigen::Vector3d away = stretch > 1e-12 ? Eigen::Vector3d(e_t / stretch) : slide;
    state.anchor = surface - (kinetic / cfg.tangential_stiffness.si) * away;
    state.stuck = false;
    out.slipping = true;
  }
  out.force = out.normal * n + tangential;
  return out;
}

void validate_ground_model(const dsl::GroundModelConfig& cfg, const SourceLoc& where) {
  auto bad = [&](const char* key, const std::string& msg) { throw InputError(where, std::string("dynamics.ground.") + key, msg); };
  auto check = [&](const char* key, double value, bool positive) {
    if (!std::isfinite(value) || value < 0 || (positive && value == 0))
      bad(key, fmt::format("must be {}, got {}", positive ? "positive" : "zero or positive", value));
  };
  check("stiffness", cfg.stiffness.si, true);
  check("damping", cfg.damping.si, false);
  check("tangential_stiffness", cfg.tangential_stiffness.si, true);
  check("tangential_damping", cfg.tangential_damping.si, false);
  check("static_friction", cfg.static_friction, false);
  check("kinetic_friction", cfg.kinetic_friction, false);
  if (cfg.kinetic_friction > cfg.static_friction)
    bad("kinetic_friction", fmt::format("a sliding foot cannot hold more than a sticking one: kinetic_friction {} is above static_friction {}",
                                        cfg.kinetic_friction, cfg.static_friction));
}

}  // namespace blaberus::sim
