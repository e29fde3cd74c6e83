#include "plant/output_guard.h"

#include <algorithm>
#include <cmath>

#include "seam/plant_layout.h"

namespace blaberus::hardware {

void interlock(std::span<double> duties) {
  for (double& d : duties) d = std::isfinite(d) ? std::clamp(d, 0.0, 1.0) : 0.0;
  for (std::size_t m = 0; m + 1 < duties.size(); m += seam::kValvesPerMuscle) {
    double& in = duties[m];
    double& out = duties[m + 1];
    if (in <= 0 || out <= 0) continue;
    if (in >= out) in -= out, out = 0;
    else out -= in, in = 0;
  }
}

OutputGuard::OutputGuard(GuardSettings settings)
    : s_(std::move(settings)), previous_(s_.joints.size() * seam::kValvesPerJoint, 0.0), limited_(s_.joints.size(), 0) {}

void OutputGuard::apply(std::span<const double> desired, std::span<const double> angles, std::span<const double> line_pressures,
                        std::span<double> out) {
  const std::size_t n = std::min({desired.size(), out.size(), previous_.size()});
  for (std::size_t v = 0; v < n; ++v) {
    const double want = std::isfinite(desired[v]) ? std::clamp(desired[v], 0.0, 1.0) : 0.0;
    const double step = want - previous_[v];
    out[v] = std::abs(step) > s_.max_step ? (++counts_.rate_limited, previous_[v] + std::copysign(s_.max_step, step)) : want;
  }
  for (std::size_t j = 0; j < s_.joints.size() && (j + 1) * seam::kValvesPerJoint <= n; ++j) {
    limited_[j] = 0;
    const auto& lim = s_.joints[j];
    const double q = j < angles.size() ? angles[j] : NAN;
    // The muscle that turns the joint towards larger angles is the flexor when flexion is +1.
    const int up = lim.flexion > 0 ? 0 : 1;
    const auto close_inlet = [&](int muscle, std::uint64_t& counter) {
      double& inlet = out[seam::valve_index(static_cast<int>(j), static_cast<seam::Muscle>(muscle), seam::Valve::Inlet)];
      if (inlet > 0) ++counter, inlet = 0, limited_[j] = 1;
    };
    if (soft_limits_ && std::isfinite(q) && q > lim.max) close_inlet(up, counts_.soft_limited);
    if (soft_limits_ && std::isfinite(q) && q < lim.min) close_inlet(1 - up, counts_.soft_limited);
    for (int m = 0; m < 2; ++m) {
      const std::size_t line = 2 * j + static_cast<std::size_t>(m);
      if (line < line_pressures.size() && std::isfinite(line_pressures[line]) && line_pressures[line] > s_.max_line_pressure)
        close_inlet(m, counts_.pressure_limited);
    }
  }
  interlock(out.first(n));
  std::copy_n(out.begin(), n, previous_.begin());
}

void OutputGuard::sent(std::span<const double> duties) {
  std::copy_n(duties.begin(), std::min(duties.size(), previous_.size()), previous_.begin());
}

}  // namespace blaberus::hardware
