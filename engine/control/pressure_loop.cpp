#include "control/pressure_loop.h"

#include <algorithm>
#include <cmath>

#include "pneumatics/flow.h"
#include "pneumatics/valve.h"

namespace blaberus::control {

PressureLoop::PressureLoop(const pneumatics::PneumaticModel& pm, PressureLoopSettings s) : pm_(&pm), s_(s) {
  if (s_.lead < 0) s_.lead = pm.timing.close_delay;
}

double PressureLoop::feed_forward(double demand, double demand_rate, const LineReading& line) const {
  const auto& pm = *pm_;
  const double T = pm.temperature, n = pm.polytropic_exponent;
  const double v = std::max(line.volume, 1e-9);
  const double wanted_rate = (demand - line.pressure) / s_.time_constant + demand_rate;  // [Pa/s]
  // The flow that gives that rate with the volume changing as measured.
  const double mdot = v / (n * pneumatics::kGasConstantAir * T) * (wanted_rate + n * line.pressure * line.volume_rate / v);
  if (mdot > 0.0) {
    const double full = pneumatics::mass_flow(pm.flow, pm.supply.regulator_absolute, T, line.pressure, T);
    return full > 0.0 ? mdot / full : 0.0;
  }
  const double full = pneumatics::mass_flow(pm.flow, line.pressure, T, pm.atmosphere, T);
  return full > 0.0 ? mdot / full : 0.0;
}

std::array<double, 2> PressureLoop::duties(double demand, double demand_rate, const LineReading& line) const {
  if (!std::isfinite(demand) || !std::isfinite(line.pressure)) return {0.0, 0.0};
  LineReading ahead = line;
  if (std::isfinite(line.pressure_rate)) ahead.pressure += s_.lead * line.pressure_rate;
  const double error = demand - ahead.pressure;
  if (std::abs(error) < s_.deadband) return {0.0, 0.0};
  if (s_.minimum_pulse) {
    const auto& pm = *pm_;
    const double T = pm.temperature;
    const double full = error > 0 ? pneumatics::mass_flow(pm.flow, pm.supply.regulator_absolute, T, ahead.pressure, T)
                                   : pneumatics::mass_flow(pm.flow, ahead.pressure, T, pm.atmosphere, T);
    const double full_rate = full * pm.polytropic_exponent * pneumatics::kGasConstantAir * T / std::max(line.volume, 1e-9);
    // A valve already flowing the error's way (the line moving at a quarter of the full rate or
    // more) is not opened afresh: the lead has taken its closing delay into account.
    const bool flowing = std::isfinite(line.pressure_rate) && line.pressure_rate * error > 0.25 * full_rate * std::abs(error);
    if (!flowing && std::abs(error) < 0.5 * full_rate * pm.timing.close_delay) return {0.0, 0.0};
  }
  double open = s_.feed_forward ? feed_forward(demand, demand_rate, ahead) : 0.0;
  // Never against the error: a falling demand ahead of a falling volume must not open the inlet.
  if (open * error < 0.0) open = 0.0;
  open += s_.feedback * error / s_.band;
  const double d = pneumatics::duty_for_effective(std::min(1.0, std::abs(open)), pm_->timing);
  if (open > 0.0) return {d, 0.0};
  return {0.0, d};
}

}  // namespace blaberus::control
