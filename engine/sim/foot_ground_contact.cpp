#include "sim/foot_ground_contact.h"

#include <fmt/format.h>

#include <cmath>

namespace blaberus::sim {

SeedGround seed_ground(const dsl::GroundModelConfig& cfg, double foot_friction) {
  SeedGround g;
  g.stiffness = cfg.stiffness.si;
  g.damping = cfg.damping.si;
  g.friction = cfg.friction.value_or(foot_friction);
  return g;
}

void validate_ground_model(const dsl::GroundModelConfig& cfg, double foot_friction, const SourceLoc& where) {
  auto bad = [&](const char* key, const std::string& msg) { throw InputError(where, std::string("dynamics.ground.") + key, msg); };
  const SeedGround g = seed_ground(cfg, foot_friction);
  auto check = [&](const char* key, double value, bool positive) {
    if (!std::isfinite(value) || value < 0 || (positive && value == 0))
      bad(key, fmt::format("must be {}, got {}", positive ? "positive" : "zero or positive", value));
  };
  check("stiffness", g.stiffness, true);
  check("damping", g.damping, false);
  check("friction", g.friction, false);
}

}  // namespace blaberus::sim
