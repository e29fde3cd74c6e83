#pragma once
// Scenario keys of the ground a dynamic plant walks on (`dynamics.terrain`) and of how the feet
// touch it (`dynamics.ground`). The seed's simulation had both: WavyGroundProfile (a ground
// height with optional step obstacles inside a "range of ground space") and
// LinearGroundContactModel (linear springs, viscous dampers and Coulomb friction at point feet).
// sim/terrain.h and sim/foot_ground_contact.h turn these into geometry and forces.
#include <array>
#include <optional>
#include <string>

#include "dsl/archive.h"
#include "dsl/quantity_types.h"

namespace blaberus::dsl {

enum class TerrainKind { Flat, Step, Wavy, Heightfield };
template <>
struct EnumNames<TerrainKind> {
  static constexpr std::array names{std::pair{TerrainKind::Flat, "flat"}, std::pair{TerrainKind::Step, "step"},
                                    std::pair{TerrainKind::Wavy, "wavy"}, std::pair{TerrainKind::Heightfield, "heightfield"}};
};

struct TerrainConfig {
  TerrainKind kind = TerrainKind::Flat;
  Length height = inches(0);
  Length step_x = inches(12), step_height = inches(1), step_length = inches(40);
  Length amplitude = inches(0.5), wavelength = inches(24), wavelength_y = inches(0);
  std::string file;
  Length spacing = inches(1);
  Length origin_x = inches(-60), origin_y = inches(-60);
  Length extent = inches(240);
  template <class A>
  void visit(A& a) {
    a.field("kind", kind, "shape of the ground: flat | step (a raised block) | wavy (the seed's WavyGroundProfile) | heightfield (heights from a CSV file)");
    a.field("height", height, "ground level z of flat ground; the base level of the other kinds", {.min = "-100 in", .max = "100 in"});
    a.field("step_x", step_x, "step: x where the raised block starts (it runs towards +x)", {.min = "-1000 in", .max = "1000 in"});
    a.field("step_height", step_height, "step: how far the block rises above the base level", {.min = "0 in", .max = "48 in"});
    a.field("step_length", step_length, "step: length of the block along x (it spans the whole extent in y)", {.min = "0.1 in", .max = "2000 in"});
    a.field("amplitude", amplitude, "wavy: z = height + amplitude * sin(2 pi x / wavelength) [* cos(2 pi y / wavelength_y)]", {.min = "0 in", .max = "24 in"});
    a.field("wavelength", wavelength, "wavy: wavelength along x", {.min = "2 in", .max = "10000 in"});
    a.field("wavelength_y", wavelength_y, "wavy: wavelength along y (0: the ground does not vary in y)", {.min = "0 in", .max = "10000 in"});
    a.field("file", file, "heightfield: CSV of heights, one row per y and one column per x, the unit in a first line '# unit: in'; relative to the file that names it");
    a.field("spacing", spacing, "heightfield: grid spacing in x and y", {.min = "0.01 in", .max = "100 in"});
    a.field("origin_x", origin_x, "heightfield: world x of the first column", {.min = "-10000 in", .max = "10000 in"});
    a.field("origin_y", origin_y, "heightfield: world y of the first row", {.min = "-10000 in", .max = "10000 in"});
    a.field("extent", extent, "side of the square around the origin that holds the step or the waves (the seed's range of ground space); beyond it the ground is flat at the lowest level", {.min = "1 in", .max = "10000 in"});
  }
};

enum class GroundModelKind { Bullet, SpringDamper };
template <>
struct EnumNames<GroundModelKind> {
  static constexpr std::array names{std::pair{GroundModelKind::Bullet, "bullet"}, std::pair{GroundModelKind::SpringDamper, "spring_damper"}};
};

// The seed's ground (spring_damper) as Bullet's compliant contact at the foot spheres, which the
// solver integrates implicitly (sim/bullet_world.h), so damping near critical is stable at a 1 ms
// step. Defaults, assumptions (the seed's thesis reference is not available): a plastic tube foot
// on a hard lab floor, where the compliance is the foot's and the leg's, not the floor's.
// Stiffness: a tripod carries the 33 lb robot on three feet, 49 N each, which sinks 20 kN/m by
// 2.5 mm, a few millimetres. Damping: 450 N s/m is a damping ratio of 0.71 for that 5 kg share
// (critical 2 sqrt(k m) = 632 N s/m; a drop then rebounds at about 4 % of its speed) and overdamps
// the light foot itself (0.1 kg: critical 89 N s/m), so a foot does not bounce at touchdown.
// Friction: one Coulomb coefficient (Bullet's), the foot's own (dynamics.feet.<type>.friction:
// tube 0.9, claw 0.35) unless set here.
struct GroundModelConfig {
  GroundModelKind model = GroundModelKind::Bullet;
  Stiffness stiffness{2e4};
  Damping damping{450};
  std::optional<double> friction;
  template <class A>
  void visit(A& a) {
    a.field("model", model, "how feet touch the ground: bullet (Bullet's rigid contacts and friction) | spring_damper (the seed's linear spring, viscous damper and Coulomb friction at each foot, integrated implicitly)");
    a.field("stiffness", stiffness, "spring_damper: normal force per penetration depth of the foot sphere", {.min = "1 N/m", .max = "1e9 N/m"});
    a.field("damping", damping, "spring_damper: normal force per penetration rate (the ground never pulls)", {.min = "0 N*s/m", .max = "1e7 N*s/m"});
    a.field("friction", friction, "spring_damper: Coulomb coefficient (a foot sticks while its sideways force is within friction * normal force, else slides against that); default the foot's (dynamics.feet.<type>.friction)", {.min = "0", .max = "10"});
  }
};

}  // namespace blaberus::dsl
