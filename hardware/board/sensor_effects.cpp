#include "board/sensor_effects.h"

#include <algorithm>
#include <cmath>

namespace blaberus::hardware {

EmulatedSensors::EmulatedSensors(const ChannelMap& map, const ChannelCalibration& cal, std::vector<std::pair<double, double>> rom, SensorEffects e,
                                 std::uint64_t seed)
    : map_(map), cal_(cal), rom_(std::move(rom)), e_(e), rng_(seed), filtered_(static_cast<std::size_t>(map.inputs), 0.0),
      backlash_(static_cast<std::size_t>(map.inputs), 0.0) {}

double EmulatedSensors::quantise(double count) const { return std::clamp(std::round(count), 0.0, cal_.full()); }

void EmulatedSensors::read(std::span<const double> angles, std::span<const double> pressures, double dt, std::span<std::uint16_t> counts) {
  const double alpha = e_.lag > 0 && primed_ ? 1.0 - std::exp(-dt / e_.lag) : 1.0;
  std::fill(counts.begin(), counts.end(), 0);
  for (std::size_t j = 0; j < map_.joints.size(); ++j) {
    const auto& jc = map_.joints[j];
    const auto [lo, hi] = rom_[j];
    const double mid = 0.5 * (lo + hi), half = std::max(1e-9, 0.5 * (hi - lo));
    for (std::size_t side = 0; side < 2; ++side) {
      const auto c = static_cast<std::size_t>(jc.angle[side]);
      double q = angles[j];
      // The mount's backlash: the sensor follows the joint only once it leaves the band.
      double& b = backlash_[c];
      if (!primed_) b = q;
      if (q > b + e_.hysteresis) b = q - e_.hysteresis;
      if (q < b - e_.hysteresis) b = q + e_.hysteresis;
      q = b;
      const double u = (q - mid) / half;
      q -= std::copysign(e_.end_nonlinearity * u * u, u);
      double& f = filtered_[c];
      f = primed_ ? f + alpha * (q - f) : q;
      const double noisy = f + (e_.angle_noise > 0 ? e_.angle_noise * gauss_(rng_) : 0.0);
      counts[c] = static_cast<std::uint16_t>(quantise(cal_.angle_count(static_cast<int>(j), static_cast<int>(side), noisy)));
    }
    for (std::size_t m = 0; m < 2; ++m) {
      const auto c = static_cast<std::size_t>(jc.pressure[m]);
      const int line = static_cast<int>(2 * j + m);
      const double p = 2 * j + m < pressures.size() && std::isfinite(pressures[2 * j + m]) ? pressures[2 * j + m] : cal_.atmosphere();
      double& f = filtered_[c];
      f = primed_ ? f + alpha * (p - f) : p;
      const double noisy = f + (e_.pressure_noise > 0 ? e_.pressure_noise * gauss_(rng_) : 0.0);
      counts[c] = static_cast<std::uint16_t>(quantise(cal_.pressure_count(line, noisy)));
    }
  }
  primed_ = true;
}

}  // namespace blaberus::hardware
