#pragma once
// What a real sensor does to a reading before a controller sees it: the signal lags (the
// potentiometer's and transducer's filters), picks up noise, and an ADC clamps it to its
// calibrated span and rounds it to one of 2^bits counts. A simulated plant applies this to its
// exact readings; the hardware emulator shares it, so both look like Robot V's electronics.
#include <array>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "dsl/sensor_config.h"
#include "seam/sensors.h"

namespace blaberus::sim {

class SensorModel {
 public:
  // angle_ranges: each joint's range of motion [rad] (min, max), in layout order; the ADC spans
  // it widened by cfg.calibration_margin on both sides. Pressures [Pa, absolute] are read over
  // [0, pressure_full_scale]. Noise comes from a std::mt19937_64 seeded with `seed`, so a run
  // is repeatable. Throws InputError for an empty or reversed range or a full scale <= 0.
  SensorModel(const dsl::SensorModelConfig& cfg, std::vector<std::pair<double, double>> angle_ranges, double pressure_full_scale,
              std::uint64_t seed);

  // Forgets the filters' past and restarts the noise from the seed.
  void reset();

  // Turns the exact readings in `s` into measured ones, in place: every present joint angle and
  // pressure is low-passed (time constant cfg.lag, stepped by dt), gets noise, is clamped to its
  // span and quantised. Joint velocities and foot readings pass unchanged. dt: time since the
  // previous call [s]; the first call after construction or reset() starts each filter at its
  // reading. Leaves `s` untouched when the model is disabled. Throws RunError if `s` has another
  // number of joints or dt is negative or not finite (a bug in the caller).
  void apply(seam::Sensors& s, double dt);

  double angle_resolution(int joint) const;                // [rad] per count
  double pressure_resolution() const { return pressure_step_; }  // [Pa] per count
  std::pair<double, double> calibrated_range(int joint) const;  // [rad] what the ADC spans

 private:
  // One reading's channel: its span, its count step and its filter's memory.
  struct Channel {
    double lo = 0, hi = 0, step = 0;
    double filtered = 0;
    bool primed = false;
  };
  double read(Channel& c, double value, double noise, double alpha);

  dsl::SensorModelConfig cfg_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double pressure_step_ = 0;
  std::vector<Channel> angles_;
  std::vector<std::array<Channel, 2>> pressures_;  // flexor, extensor per joint
};

}  // namespace blaberus::sim
