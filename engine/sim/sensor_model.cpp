#include "sim/sensor_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace blaberus::sim {

namespace {

double full_count_of(int bits) {
  if (bits < 1 || bits > 24) throw InputError(fmt::format("sensor model: bits must be 1..24, got {}", bits));
  return std::ldexp(1.0, bits) - 1;  // the highest count
}

}  // namespace

SensorModel::SensorModel(const dsl::SensorModelConfig& cfg, std::vector<model::AdcMap> angle_maps, double pressure_full_scale,
                         std::uint64_t seed)
    : cfg_(cfg), seed_(seed), rng_(seed), full_(full_count_of(cfg.bits)) {
  if (!(std::isfinite(pressure_full_scale) && pressure_full_scale > 0))
    throw InputError(fmt::format("sensor model: the pressure full scale must be positive, got {} Pa", pressure_full_scale));
  pressure_step_ = pressure_full_scale / full_;
  for (std::size_t j = 0; j < angle_maps.size(); ++j) {
    const model::AdcMap& m = angle_maps[j];
    if (!(std::isfinite(m.offset) && std::isfinite(m.gain) && m.gain != 0))
      throw InputError(fmt::format("sensor model: joint {} has no usable A/D map (count = {} + {} * angle)", j, m.offset, m.gain));
    angles_.push_back({m});
    const Channel p{{0.0, full_ / pressure_full_scale}};
    pressures_.push_back({p, p});
  }
}

SensorModel::SensorModel(const dsl::SensorModelConfig& cfg, const std::vector<std::pair<double, double>>& angle_ranges,
                         double pressure_full_scale, std::uint64_t seed)
    : SensorModel(cfg, span_maps(angle_ranges, cfg.calibration_margin.si, cfg.bits), pressure_full_scale, seed) {}

std::vector<model::AdcMap> SensorModel::span_maps(const std::vector<std::pair<double, double>>& angle_ranges, double margin, int bits) {
  const double full = full_count_of(bits);
  std::vector<model::AdcMap> maps;
  for (std::size_t j = 0; j < angle_ranges.size(); ++j) {
    const auto [lo, hi] = angle_ranges[j];
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      throw InputError(fmt::format("sensor model: joint {} has no angle range to calibrate to ({} .. {} rad)", j, lo, hi));
    const double gain = full / ((hi + margin) - (lo - margin));
    maps.push_back({-(lo - margin) * gain, gain});
  }
  return maps;
}

model::AdcMap SensorModel::rescaled(const model::AdcMap& m, double from_full, int bits) {
  const double k = full_count_of(bits) / from_full;
  return {m.offset * k, m.gain * k};
}

void SensorModel::reset() {
  rng_.seed(seed_);
  gauss_.reset();
  for (auto& c : angles_) c.primed = false;
  for (auto& pair : pressures_)
    for (auto& c : pair) c.primed = false;
}

double SensorModel::angle_resolution(int joint) const { return 1.0 / std::abs(angles_.at(static_cast<std::size_t>(joint)).map.gain); }

std::pair<double, double> SensorModel::calibrated_range(int joint) const {
  const auto& m = angles_.at(static_cast<std::size_t>(joint)).map;
  const double a = m.angle(0), b = m.angle(full_);
  return {std::min(a, b), std::max(a, b)};
}

double SensorModel::read(Channel& c, double value, double noise, double alpha) {
  if (!c.primed) {
    c.filtered = value;  // a sensor switched on reads its input, not a ramp from zero
    c.primed = true;
  } else {
    c.filtered += alpha * (value - c.filtered);
  }
  double x = c.filtered;
  if (noise > 0) x += noise * gauss_(rng_);
  // NaN passes through: a plant that produced one has failed, and hiding it in a count would not help.
  if (std::isnan(x)) return x;
  const double count = std::clamp(std::round(c.map.count(x)), 0.0, full_);
  return c.map.angle(count);
}

void SensorModel::apply(seam::Sensors& s, double dt) {
  if (!cfg_.enabled.value_or(false)) return;
  if (static_cast<std::size_t>(s.joint_count()) != angles_.size())
    throw RunError(fmt::format("sensor model made for {} joints applied to readings of {}", angles_.size(), s.joint_count()));
  if (!(std::isfinite(dt) && dt >= 0)) throw RunError(fmt::format("sensor model stepped by dt = {} s", dt));
  // Exact discretisation of the first-order lag, so the response does not depend on dt.
  const double alpha = cfg_.lag.si > 0 ? -std::expm1(-dt / cfg_.lag.si) : 1.0;
  for (int j = 0; j < s.joint_count(); ++j) {
    seam::JointSensors& js = s.joint(j);
    Channel& a = angles_[static_cast<std::size_t>(j)];
    if (js.angle) js.angle = read(a, *js.angle, cfg_.angle_noise.si, alpha);
    else a.primed = false;  // a reading that comes back starts afresh
    for (seam::Muscle m : {seam::Muscle::Flexor, seam::Muscle::Extensor}) {
      Channel& c = pressures_[static_cast<std::size_t>(j)][static_cast<std::size_t>(m)];
      auto& p = js.pressure(m);
      if (p) p = read(c, *p, cfg_.pressure_noise.si, alpha);
      else c.primed = false;
    }
  }
}

}  // namespace blaberus::sim
