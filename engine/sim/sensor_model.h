#pragma once
// What a real sensor does to a reading before a controller sees it: the signal lags (the
// potentiometer's and transducer's filters), picks up noise, and an ADC turns it into one of
// 2^bits integer counts, which the controller turns back into an angle or pressure. A simulated
// plant applies this to its exact readings; the hardware emulator shares it, so both look like
// Robot V's electronics.
//
// Each angle channel is an affine map count = offset + gain * angle (model::AdcMap): for Robot V
// the seed's table 11 (reading = b + m * degrees, robot.sensors.calibration), else the joint's
// range of motion widened by dynamics.sensors.calibration_margin spread over the counts. A reading
// is round(offset + gain * angle) clamped to 0..2^bits - 1, converted back with the inverse map,
// so it is always within half a count of the angle inside the span and saturates outside it.
#include <array>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "dsl/sensor_config.h"
#include "model/joint_calibration.h"
#include "seam/sensors.h"

namespace blaberus::sim {

class SensorModel {
 public:
  // angle_maps: per joint in layout order, its A/D map in counts of cfg.bits (0..2^bits - 1).
  // Pressures [Pa, absolute] are read over [0, pressure_full_scale]. Noise comes from a
  // std::mt19937_64 seeded with `seed`, so a run is repeatable. Throws InputError for a map with
  // no gain or a full scale <= 0.
  SensorModel(const dsl::SensorModelConfig& cfg, std::vector<model::AdcMap> angle_maps, double pressure_full_scale, std::uint64_t seed);
  // The generic span: angle_ranges (min, max) [rad] per joint, widened by cfg.calibration_margin on
  // both sides. InputError for an empty or reversed range.
  SensorModel(const dsl::SensorModelConfig& cfg, const std::vector<std::pair<double, double>>& angle_ranges, double pressure_full_scale,
              std::uint64_t seed);

  // The generic span's maps, in counts of `bits`.
  static std::vector<model::AdcMap> span_maps(const std::vector<std::pair<double, double>>& angle_ranges, double margin, int bits);
  // A calibration written in counts 0..from_full (table 11: 255) as counts of `bits`: the same
  // voltage span read finer or coarser.
  static model::AdcMap rescaled(const model::AdcMap& m, double from_full, int bits);

  // Forgets the filters' past and restarts the noise from the seed.
  void reset();

  // Turns the exact readings in `s` into measured ones, in place: every present joint angle and
  // pressure is low-passed (time constant cfg.lag, stepped by dt), gets noise and is read through
  // its A/D (quantised, saturating at the counts' ends). Joint velocities and foot readings pass
  // unchanged. dt: time since the previous call [s]; the first call after construction or reset()
  // starts each filter at its reading. Leaves `s` untouched when the model is disabled. Throws
  // RunError if `s` has another number of joints or dt is negative or not finite (a bug in the
  // caller).
  void apply(seam::Sensors& s, double dt);

  double angle_resolution(int joint) const;                      // [rad] per count
  double pressure_resolution() const { return pressure_step_; }  // [Pa] per count
  std::pair<double, double> calibrated_range(int joint) const;   // [rad] angles at the lowest and highest counts, ascending
  const model::AdcMap& angle_map(int joint) const { return angles_.at(static_cast<std::size_t>(joint)).map; }
  double full_count() const { return full_; }  // 2^bits - 1

 private:
  // One reading's channel: its A/D map and its filter's memory.
  struct Channel {
    model::AdcMap map;
    double filtered = 0;
    bool primed = false;
  };
  double read(Channel& c, double value, double noise, double alpha);

  dsl::SensorModelConfig cfg_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double full_ = 255, pressure_step_ = 0;
  std::vector<Channel> angles_;
  std::vector<std::array<Channel, 2>> pressures_;  // flexor, extensor per joint
};

}  // namespace blaberus::sim
