#pragma once
// What the emulated board's electronics do to the simulated robot's exact readings before they
// become counts on the wire: the same lag and noise as the simulated sensor model
// (dynamics.sensors), and for the flexible angle sensors (seed 8.1.1) a hysteresis band (the
// rubber mount: the reading lags the joint by up to the band when the motion reverses) and an
// under-reading near the ends of the joint's span, then the calibration in reverse and the
// A/D's quantisation to 0 .. 2^bits - 1.
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "dsl/sensor_config.h"
#include "plant/calibration.h"
#include "plant/channel_map.h"

namespace blaberus::hardware {

struct SensorEffects {
  double hysteresis = 0;        // [rad] half width of the backlash band
  double end_nonlinearity = 0;  // [rad] under-reading at the ends of the span
  double angle_noise = 0;       // [rad] standard deviation
  double pressure_noise = 0;    // [Pa] standard deviation
  double lag = 0;               // [s] first-order time constant
};

class EmulatedSensors {
 public:
  // rom: per joint (min, max) [rad], where the flexible sensor's ends are.
  EmulatedSensors(const ChannelMap& map, const ChannelCalibration& cal, std::vector<std::pair<double, double>> rom, SensorEffects e, std::uint64_t seed);

  // angles [rad] per joint, line pressures [Pa, absolute] per line (2 per joint; NaN: vented);
  // dt [s] since the previous call. Fills counts per input channel.
  void read(std::span<const double> angles, std::span<const double> pressures, double dt, std::span<std::uint16_t> counts);

 private:
  double quantise(double count) const;

  const ChannelMap& map_;
  const ChannelCalibration& cal_;
  std::vector<std::pair<double, double>> rom_;
  SensorEffects e_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  std::vector<double> filtered_;  // per input channel, in engine units
  std::vector<double> backlash_;  // per angle channel: the mount's output angle
  bool primed_ = false;
};

}  // namespace blaberus::hardware
