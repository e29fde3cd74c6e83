#pragma once
// Scenario keys of the Bullet dynamics (`dynamics:`) and of the walking task (`walking:`): the
// physics step and Bullet's settings, feet and segment contact shapes, the divergence guard,
// the run mode (air, supported, ground, standing) and the initial state.
#include <array>
#include <map>
#include <optional>
#include <string>

#include "dsl/archive.h"
#include "dsl/puppet_config.h"
#include "dsl/quantity_types.h"
#include "dsl/sensor_config.h"
#include "dsl/terrain_config.h"

namespace blaberus::dsl {

using Acceleration = Q<Dim{1, 0, -2, 0}>;
using AngularDampingQ = Q<Dim{2, 1, -1, -1}>;  // N*m*s/rad
using Impulse = Q<Dim{1, 1, -1, 0}>;           // N*s
using Energy = Q<Dim{2, 1, -2, 0}>;            // J (same dimension as a torque)

enum class FootKind { Claw, Tube };
template <>
struct EnumNames<FootKind> {
  static constexpr std::array names{std::pair{FootKind::Claw, "claw"}, std::pair{FootKind::Tube, "tube"}};
};

struct FootTypeConfig {
  Length radius;
  double friction = 0.5;
  template <class A>
  void visit(A& a) {
    a.field("radius", radius, "radius of the foot's contact sphere", {.min = "0.1 mm", .max = "2 in"});
    a.field("friction", friction, "Coulomb friction coefficient against the ground", {.min = "0", .max = "5"});
  }
};

// The seed's two feet: a metal point claw that slips, a plastic tube with more grip that drags.
struct FeetConfig {
  FootKind type = FootKind::Tube;
  FootTypeConfig claw{inches(0.125), 0.35};
  FootTypeConfig tube{inches(0.4), 0.9};
  const FootTypeConfig& active() const { return type == FootKind::Claw ? claw : tube; }
  template <class A>
  void visit(A& a) {
    a.field("type", type, "which foot the robot wears: claw (metal point, slips) | tube (plastic tube, grips, can drag)");
    a.field("claw", claw, "the metal claw's contact");
    a.field("tube", tube, "the plastic tube foot's contact");
  }
};

// Bullet's hidden defaults, always set explicitly.
struct BulletSettingsConfig {
  double linear_damping = 0.04, angular_damping = 0.04;
  Impulse max_applied_impulse{1000};
  AngularVelocity max_coordinate_velocity{100};
  int solver_iterations = 10;
  template <class A>
  void visit(A& a) {
    a.field("linear_damping", linear_damping, "btMultiBody linear damping (Bullet's default 0.04)", {.min = "0", .max = "1"});
    a.field("angular_damping", angular_damping, "btMultiBody angular damping (Bullet's default 0.04)", {.min = "0", .max = "1"});
    a.field("max_applied_impulse", max_applied_impulse, "cap per constraint and step (Bullet's default 1000 N*s)", {.min = "1e-6 N*s", .max = "1e6 N*s"});
    a.field("max_coordinate_velocity", max_coordinate_velocity, "cap on joint rates (Bullet's default 100 rad/s)", {.min = "0.1 rad/s", .max = "1e5 rad/s"});
    a.field("solver_iterations", solver_iterations, "constraint solver iterations per step", {.min = "1", .max = "1000"});
  }
};

struct DivergenceConfig {
  AngularVelocity max_joint_velocity{60};
  Energy max_kinetic_energy{200};
  template <class A>
  void visit(A& a) {
    a.field("max_joint_velocity", max_joint_velocity, "a joint turning faster stops the run", {.min = "0.1 rad/s", .max = "1e5 rad/s"});
    a.field("max_kinetic_energy", max_kinetic_energy, "kinetic energy above this stops the run", {.min = "1e-6 J", .max = "1e9 J"});
  }
};

struct DynamicsConfig {
  Time physics_step{1e-3};
  Acceleration gravity{9.80665};
  AngularDampingQ joint_damping{0.4};  // the muscles' viscoelastic losses, as joint_step assumes
  bool joint_limits = true;
  Length segment_radius = inches(0.25);
  double segment_friction = 0.5;
  FeetConfig feet;
  BulletSettingsConfig bullet;
  DivergenceConfig divergence;
  TerrainConfig terrain;
  GroundModelConfig ground;
  SensorModelConfig sensors;
  template <class A>
  void visit(A& a) {
    a.field("physics_step", physics_step, "Bullet step; the control period must be a whole number of steps", {.min = "10 us", .max = "10 ms"});
    a.field("gravity", gravity, "along -z", {.min = "0 m/s^2", .max = "100 m/s^2"});
    a.field("joint_damping", joint_damping, "viscous friction of every joint", {.min = "0 N*m*s/rad", .max = "1000 N*m*s/rad"});
    a.field("joint_limits", joint_limits, "the active ROM set as hard joint limits");
    a.field("segment_radius", segment_radius, "radius of the segments' collision capsules", {.min = "0.1 mm", .max = "2 in"});
    a.field("segment_friction", segment_friction, "friction of segments and body against the ground", {.min = "0", .max = "5"});
    a.field("feet", feet, "foot type and contact shapes");
    a.field("bullet", bullet, "Bullet's own settings");
    a.field("divergence", divergence, "when a run counts as diverged and stops");
    a.field("terrain", terrain, "the ground: flat | step | wavy | heightfield");
    a.field("ground", ground, "contact model at the feet: bullet | spring_damper (the seed's)");
    a.field("sensors", sensors, "sensor model on the plant's readings (on by default in the walking task: Robot V's 8-bit A/D)");
  }
};

enum class WalkingMode { Air, Supported, Ground, Standing };
template <>
struct EnumNames<WalkingMode> {
  static constexpr std::array names{std::pair{WalkingMode::Air, "air"}, std::pair{WalkingMode::Supported, "supported"},
                                    std::pair{WalkingMode::Ground, "ground"}, std::pair{WalkingMode::Standing, "standing"}};
};

enum class PrechargeKind { InverseStatics, Uniform, None };
template <>
struct EnumNames<PrechargeKind> {
  static constexpr std::array names{std::pair{PrechargeKind::InverseStatics, "inverse_statics"},
                                    std::pair{PrechargeKind::Uniform, "uniform"}, std::pair{PrechargeKind::None, "none"}};
};

struct InitialConfig {
  std::string pose;                 // a pose file (poses/standing.yaml); empty: the gait's first targets
  std::optional<Length> body_height;  // body origin above the ground; default: the lowest foot just touches
  Length drop = inches(0.25);
  PrechargeKind precharge = PrechargeKind::InverseStatics;
  Pressure pressure = psi(20);      // gauge: uniform pressure, or the co-contraction base of the inverse statics
  // Joint name -> angle added to the pose on every leg with that joint; positive moves the foot
  // away from the body's middle along x (assemble/initial_pose.h). The seed's gamma rotation test (9.5.3).
  std::map<std::string, Angle> offsets;
  template <class A>
  void visit(A& a) {
    a.field("pose", pose, "pose file of the initial joint angles; default: the gait's first foot targets through IK");
    a.field("body_height", body_height, "body origin above the ground at the start; default: the lowest foot at `drop` above it", {.min = "0 m", .max = "10 m"});
    a.field("drop", drop, "the robot starts this far above the ground and drops (the seed's start)", {.min = "0 in", .max = "10 in"});
    a.field("precharge", precharge, "muscle pressures at the start: inverse_statics (hold the pose under gravity) | uniform | none");
    a.field("pressure", pressure, "gauge pressure of uniform precharge, and the co-contraction level of inverse_statics", {.min = "0 psi", .max = "150 psi"});
    a.field("offsets", offsets,
            "joint name -> angle added to `pose` (also the held pose) on every leg that has the joint; positive moves each foot away from "
            "the body's middle (x = 0) along the body, negative toward it (seed 9.5.3: gamma rotated outward / inward)");
  }
};

struct WalkingConfig {
  WalkingMode mode = WalkingMode::Ground;
  Time duration{10};
  Time settle{2};
  double support_fraction = 0.5;
  Length air_clearance = inches(2);
  std::string figure_leg = "RF";
  InitialConfig initial;
  PuppetConfig puppet;
  template <class A>
  void visit(A& a) {
    a.field("mode", mode, "air (body held, feet free) | supported (a support carries part of the weight) | ground | standing (hold the pose)");
    a.field("duration", duration, "simulated time", {.min = "1 ms", .max = "100000 s"});
    a.field("settle", settle, "metrics ignore the start up to this time", {.min = "0 s", .max = "100000 s"});
    a.field("support_fraction", support_fraction, "supported: share of the weight the support carries", {.min = "0", .max = "1"});
    a.field("air_clearance", air_clearance, "air: lowest reachable foot point above the ground", {.min = "0 in", .max = "1 m"});
    a.field("figure_leg", figure_leg, "leg of the joint-angle figure");
    a.field("initial", initial, "initial pose, height and muscle pressures");
    a.field("puppet", puppet, "play joint targets from a puppet file instead of the gait and IK: {file: walk.puppet.csv, max_joint_speed: 500 deg/s, rom_margin: 5 deg}");
  }
};

}  // namespace blaberus::dsl
