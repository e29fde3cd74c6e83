#include "control/pressure_ramp.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace blaberus::control {

PressureRamp::PressureRamp(std::vector<double> target, double atmosphere, PressureRampSettings s)
    : target_(std::move(target)), start_(target_.size(), atmosphere), slope_(target_.size(), 0.0), demand_(target_.size(), atmosphere),
      atmosphere_(atmosphere), s_(s) {
  if (!(s_.duration > 0) || !(s_.max_rate > 0) || !(s_.band > 0) || !(s_.control_dt > 0)) throw RunError("pressure ramp: duration, rate, band and period must be positive");
}

double PressureRamp::length() const {
  double t = 0;
  for (std::size_t l = 0; l < target_.size(); ++l)
    if (slope_[l] > 0) t = std::max(t, std::abs(target_[l] - start_[l]) / slope_[l]);
  return t;
}

void PressureRamp::operator()(const seam::Sensors& sensors, seam::Commands& cmd) {
  const auto line_reading = [&](std::size_t l) -> const std::optional<double>& {
    const auto& js = sensors.joint(static_cast<int>(l / 2));
    return l % 2 == 0 ? js.flexor_pressure : js.extensor_pressure;
  };
  if (tick_ == 0)
    for (std::size_t l = 0; l < target_.size(); ++l) {
      const auto& p = line_reading(l);
      start_[l] = p && std::isfinite(*p) ? *p : atmosphere_;
      slope_[l] = std::min(std::abs(target_[l] - start_[l]) / s_.duration, s_.max_rate);
    }
  const double t = static_cast<double>(tick_) * s_.control_dt;
  for (std::size_t l = 0; l < target_.size(); ++l) {
    const double span = target_[l] - start_[l];
    const double moved = std::min(std::abs(span), slope_[l] * t);
    const double d = start_[l] + std::copysign(moved, span);
    if (tick_ > 0) largest_step_ = std::max(largest_step_, std::abs(d - demand_[l]));
    demand_[l] = d;
  }
  for (int j = 0; j < cmd.joint_count(); ++j) {
    std::array<double, seam::kValvesPerJoint> duty{};
    for (int m = 0; m < 2; ++m) {
      const auto l = static_cast<std::size_t>(2 * j + m);
      const auto& p = line_reading(l);
      if (!p || !std::isfinite(*p)) continue;  // no reading: both valves stay closed
      const double e = (demand_[l] - *p) / s_.band;
      duty[static_cast<std::size_t>(2 * m)] = std::clamp(e, 0.0, 1.0);       // inlet
      duty[static_cast<std::size_t>(2 * m + 1)] = std::clamp(-e, 0.0, 1.0);  // outlet
    }
    cmd.set_duties(j, duty);
  }
  ++tick_;
}

}  // namespace blaberus::control
