#pragma once
// Scenario keys of inverse kinematics: the IK method a scenario uses (`ik:`), and the tasks
// that build reachable-point grids, train networks and run the seed's validation study.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dsl/archive.h"
#include "dsl/quantity_types.h"

namespace blaberus::dsl {

enum class IkMethod { Nn, Mmp };
template <>
struct EnumNames<IkMethod> {
  static constexpr std::array names{std::pair{IkMethod::Nn, "nn"}, std::pair{IkMethod::Mmp, "mmp"}};
};

struct MmpConfig {
  std::map<std::string, double> stiffness_scale;  // per joint name, times 1 / range^2
  int steps = 20;
  Length tolerance = inches(1e-6);
  template <class A>
  void visit(A& a) {
    a.field("stiffness_scale", stiffness_scale,
            "per-joint factor on the default stiffness K_j = 1 / range^2, e.g. {cf: 2}", {.min = "1e-6", .max = "1e6"});
    a.field("steps", steps, "integration steps from the mid-range pose to the target", {.min = "1", .max = "10000"});
    a.field("tolerance", tolerance, "how close FK of the solution must be to the target", {.min = "1e-12 m", .max = "1 in"});
  }
};

// Weights files per leg type, relative to the file that names them.
struct IkWeightsConfig {
  std::string front, middle, rear;
  template <class A>
  void visit(A& a) {
    a.field("front", front, "weights file of the front-leg network");
    a.field("middle", middle, "weights file of the middle-leg network");
    a.field("rear", rear, "weights file of the rear-leg network");
  }
};

// A Cartesian box of foot targets in a leg's BC frame (right-side leg; left legs mirror y).
struct GridBoxConfig {
  std::array<Length, 2> x{inches(-12), inches(2)};
  std::array<Length, 2> y{inches(-16), inches(-4)};
  std::array<Length, 2> z{inches(-12), inches(-6)};
  Length spacing = inches(0.5);
  template <class A>
  void visit(A& a) {
    a.field("x", x, "x range [min, max] of the box", {.required = true, .min = "-1 m", .max = "1 m"});
    a.field("y", y, "y range [min, max] (right-side leg)", {.required = true, .min = "-1 m", .max = "1 m"});
    a.field("z", z, "z range [min, max]", {.required = true, .min = "-1 m", .max = "1 m"});
    a.field("spacing", spacing, "distance between grid points", {.min = "0.01 in", .max = "10 in"});
  }
};

// Networks trained for the leg type's own geometry when the named weights file does not fit it
// (a design variant), cached outside the run folders (ik/network_cache.h).
struct IkCacheConfig {
  bool train = false;
  std::string folder;  // "" : $BLABERUS_IK_CACHE, else $XDG_CACHE_HOME/blaberus/ik, else ~/.cache/blaberus/ik
  // The boxes of the shipped ik_train scenarios: they cover the walking paths' foot targets.
  GridBoxConfig front{{inches(-1), inches(9)}, {inches(-11.25), inches(-8.75)}, {inches(-10), inches(-4)}, inches(0.5)};
  GridBoxConfig middle{{inches(-10), inches(0)}, {inches(-13.25), inches(-10.75)}, {inches(-9.5), inches(-5.5)}, inches(0.5)};
  GridBoxConfig rear{{inches(-15), inches(-9)}, {inches(-11.25), inches(-8.75)}, {inches(-9.5), inches(-5.5)}, inches(0.5)};
  int hidden = 0;
  int max_iterations = 400;
  int max_validation_fails = 25;
  int restarts = 2;
  double validation_fraction = 0.15;
  Angle rom_margin = degrees(10);
  std::uint64_t seed = 1;
  template <class A>
  void visit(A& a) {
    a.field("train", train, "with method nn: train (once, then cached) a network for each leg type whose weights file does not fit its geometry, or names none");
    a.field("folder", folder, "cache folder, relative to this file; default $BLABERUS_IK_CACHE, else $XDG_CACHE_HOME/blaberus/ik, else ~/.cache/blaberus/ik");
    a.field("front", front, "grid of foot targets the front network is trained on");
    a.field("middle", middle, "grid of foot targets the middle network is trained on");
    a.field("rear", rear, "grid of foot targets the rear network is trained on");
    a.field("hidden", hidden, "hidden-layer size; 0: the seed's 15 / 12 / 9", {.min = "0", .max = "64"});
    a.field("max_iterations", max_iterations, "Levenberg-Marquardt iterations", {.min = "1", .max = "100000"});
    a.field("max_validation_fails", max_validation_fails, "stop after this many iterations without a better validation error", {.min = "1", .max = "100000"});
    a.field("restarts", restarts, "independent initialisations; the lowest validation error wins", {.min = "1", .max = "100"});
    a.field("validation_fraction", validation_fraction, "share of grid solutions held out for validation", {.min = "0", .max = "0.5"});
    a.field("rom_margin", rom_margin, "grid solutions up to this far outside the ROM are kept for training", {.min = "0 deg", .max = "90 deg"});
    a.field("seed", seed, "training seed (part of the cache key: the same key gives the same weights)");
  }
};

struct IkConfig {
  IkMethod method = IkMethod::Mmp;
  IkWeightsConfig weights;
  MmpConfig mmp;
  IkCacheConfig cache;
  template <class A>
  void visit(A& a) {
    a.field("method", method, "how joint angles are found for foot targets: nn | mmp");
    a.field("weights", weights, "network weights files per leg type (method nn)");
    a.field("mmp", mmp, "settings of the Modified Moore-Penrose solver");
    a.field("cache", cache, "networks trained for the geometry when a weights file does not fit it (design variants)");
  }
};

struct IkGridTaskConfig {
  std::vector<std::string> legs{"RF", "RM", "RR"};
  std::map<std::string, GridBoxConfig> boxes;  // by leg type; defaults below when absent
  std::string rom;
  template <class A>
  void visit(A& a) {
    a.field("legs", legs, "legs whose grids are solved");
    a.field("boxes", boxes, "grid box per leg type (front, middle, rear); default: the seed's boxes, front moved to cover its path");
    a.field("rom", rom, "named ROM set; default: the robot's default_rom");
  }
};

struct IkTrainTaskConfig {
  std::string leg = "RF";  // the right-side leg whose type is trained
  GridBoxConfig box;
  int hidden = 0;          // 0: the seed's size for the leg type (15 / 12 / 9)
  double validation_fraction = 0.15;
  int max_iterations = 400;
  int max_validation_fails = 25;
  int restarts = 2;
  Angle rom_margin = degrees(10);
  std::string weights_out;  // where `blaberus ik train` installs the weights, relative to the scenario
  std::string rom;
  template <class A>
  void visit(A& a) {
    a.field("leg", leg, "right-side leg whose type the network is for: RF, RM or RR");
    a.field("box", box, "grid of foot targets solved by MMP for training", {.required = true});
    a.field("hidden", hidden, "hidden-layer size; 0: the seed's 15 / 12 / 9", {.min = "0", .max = "64"});
    a.field("validation_fraction", validation_fraction, "share of grid solutions held out for validation", {.min = "0", .max = "0.5"});
    a.field("max_iterations", max_iterations, "Levenberg-Marquardt iterations", {.min = "1", .max = "100000"});
    a.field("max_validation_fails", max_validation_fails, "stop after this many iterations without a better validation error", {.min = "1", .max = "100000"});
    a.field("restarts", restarts, "independent initialisations; the lowest validation error wins", {.min = "1", .max = "100"});
    a.field("rom_margin", rom_margin, "grid solutions up to this far outside the ROM are kept for training", {.min = "0 deg", .max = "90 deg"});
    a.field("weights_out", weights_out, "weights file `blaberus ik train` writes, relative to this scenario file", {.required = true});
    a.field("rom", rom, "named ROM set; default: the robot's default_rom");
  }
};

struct IkValidationTaskConfig {
  std::vector<std::string> legs{"RF", "RM", "RR"};
  std::vector<IkMethod> methods{IkMethod::Nn, IkMethod::Mmp};
  int samples = 240;          // points around each closed path
  Time period = seconds(1.2); // time for one loop (the time axis of the error figures)
  std::map<std::string, std::string> seed_networks;  // leg type -> the seed's printed network, also evaluated
  std::string rom;
  template <class A>
  void visit(A& a) {
    a.field("legs", legs, "right-side legs whose seed paths are run (RF, RM, RR)");
    a.field("methods", methods, "IK methods compared: nn | mmp");
    a.field("samples", samples, "points around each closed foot path", {.min = "8", .max = "100000"});
    a.field("period", period, "duration of one loop around the path", {.min = "1 ms", .max = "100 s"});
    a.field("seed_networks", seed_networks, "the seed's printed networks per leg type, evaluated beside ours");
    a.field("rom", rom, "named ROM set; default: the robot's default_rom");
  }
};

}  // namespace blaberus::dsl
