#include "sim/sensor_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace blaberus::sim {

SensorModel::SensorModel(const dsl::SensorModelConfig& cfg, std::vector<std::pair<double, double>> angle_ranges,
                         double pressure_full_scale, std::uint64_t seed)
    : cfg_(cfg), seed_(seed), rng_(seed) {
  if (cfg.bits < 1 || cfg.bits > 24) throw InputError(fmt::format("sensor model: bits must be 1..24, got {}", cfg.bits));
  if (!(std::isfinite(pressure_full_scale) && pressure_full_scale > 0))
    throw InputError(fmt::format("sensor model: the pressure full scale must be positive, got {} Pa", pressure_full_scale));
  const double counts = std::ldexp(1.0, cfg.bits) - 1;  // steps between the lowest and highest count
  pressure_step_ = pressure_full_scale / counts;
  const double margin = cfg.calibration_margin.si;
  for (std::size_t j = 0; j < angle_ranges.size(); ++j) {
    const auto [lo, hi] = angle_ranges[j];
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      throw InputError(fmt::format("sensor model: joint {} has no angle range to calibrate to ({} .. {} rad)", j, lo, hi));
    Channel c;
    c.lo = lo - margin;
    c.hi = hi + margin;
    c.step = (c.hi - c.lo) / counts;
    angles_.push_back(c);
    Channel p;
    p.lo = 0;
    p.hi = pressure_full_scale;
    p.step = pressure_step_;
    pressures_.push_back({p, p});
  }
}

void SensorModel::reset() {
  rng_.seed(seed_);
  gauss_.reset();
  for (auto& c : angles_) c.primed = false;
  for (auto& pair : pressures_)
    for (auto& c : pair) c.primed = false;
}

double SensorModel::angle_resolution(int joint) const { return angles_.at(static_cast<std::size_t>(joint)).step; }

std::pair<double, double> SensorModel::calibrated_range(int joint) const {
  const auto& c = angles_.at(static_cast<std::size_t>(joint));
  return {c.lo, c.hi};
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
  x = std::clamp(x, c.lo, c.hi);
  return c.lo + std::round((x - c.lo) / c.step) * c.step;
}

void SensorModel::apply(seam::Sensors& s, double dt) {
  if (!cfg_.enabled) return;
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
