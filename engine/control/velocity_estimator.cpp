#include "control/velocity_estimator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/errors.h"

namespace blaberus::control {

VelocityEstimator::VelocityEstimator(int joints, double cutoff_hz) : fc_(cutoff_hz) {
  if (joints < 0) throw InputError(fmt::format("velocity estimator: {} joints", joints));
  if (!(cutoff_hz > 0)) throw InputError(fmt::format("velocity estimator: the cutoff must be positive, not {} Hz", cutoff_hz));
  const auto n = static_cast<std::size_t>(joints);
  prev_q_.assign(n, 0.0);
  prev_t_.assign(n, 0.0);
  v_.assign(n, 0.0);
  primed_.assign(n, 0);
}

double VelocityEstimator::update(int j, double q, double t) {
  const auto k = static_cast<std::size_t>(j);
  double& v = v_.at(k);
  if (!primed_[k]) {
    primed_[k] = 1;
    prev_q_[k] = q;
    prev_t_[k] = t;
    v = 0.0;
    return v;
  }
  const double dt = t - prev_t_[k];
  if (!(dt > 0) || !std::isfinite(q)) return v;
  const double diff = (q - prev_q_[k]) / dt;
  if (dt != gain_dt_) {
    gain_dt_ = dt;
    gain_ = std::isinf(fc_) ? 1.0 : -std::expm1(-2.0 * std::numbers::pi * fc_ * dt);
  }
  v += gain_ * (diff - v);
  prev_q_[k] = q;
  prev_t_[k] = t;
  return v;
}

void VelocityEstimator::reset() {
  std::fill(primed_.begin(), primed_.end(), 0);
  std::fill(v_.begin(), v_.end(), 0.0);
}

}  // namespace blaberus::control
