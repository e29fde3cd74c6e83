#include "plant/input_monitor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace blaberus::hardware {

InputMonitor::InputMonitor(const ChannelMap& map, const ChannelCalibration& cal, PlausibilitySettings s)
    : map_(map), cal_(cal), s_(s), tracks_(static_cast<std::size_t>(map.inputs)), partner_(static_cast<std::size_t>(map.inputs), -1),
      flags_(static_cast<std::size_t>(map.inputs), 0), disagree_(map.joints.size(), 0) {
  for (const auto& jc : map.joints) {
    partner_[static_cast<std::size_t>(jc.angle[0])] = jc.angle[1];
    partner_[static_cast<std::size_t>(jc.angle[1])] = jc.angle[0];
  }
}

std::string InputMonitor::check(std::span<const std::uint16_t> counts, double t) {
  const int full = static_cast<int>(cal_.full());
  std::string problem;
  for (std::size_t c = 0; c < tracks_.size() && c < counts.size(); ++c) {
    const auto& in = map_.input[c];
    if (in.joint < 0) continue;
    const bool angle = in.signal == InputSignal::AngleA || in.signal == InputSignal::AngleB;
    const int v = counts[c];
    Track& tr = tracks_[c];
    // An angle channel at an end count is only implausible when the other side of the joint does
    // not read the mirrored end too: both at their ends is a joint beyond the span, one alone a
    // disconnected or shorted sensor.
    bool at_end = angle ? (v <= 0 || v >= full) : v <= 0;
    if (at_end && angle && partner_[c] >= 0) {
      const int mirrored = full - v, other = counts[static_cast<std::size_t>(partner_[c])];
      const double tol = std::max(4.0, std::abs(cal_.angle_map(in.joint).gain) * s_.disagreement);
      if (std::abs(other - mirrored) <= tol) at_end = false;
    }
    if (!at_end) tr.saturated_since = -1;
    else if (tr.saturated_since < 0) tr.saturated_since = t;
    flags_[c] = 0;
    if (at_end && t - tr.saturated_since >= s_.saturated_for) {
      flags_[c] |= kSaturated;
      if (problem.empty())
        problem = fmt::format("input channel {} ({}) has read {} for {:.0f} ms: {}", c, in.name, v, (t - tr.saturated_since) * 1e3,
                              angle ? "the sensor is disconnected, shorted or far beyond its span" : "the pressure sensor is disconnected (a vented line reads above 0)");
    }
    if (!angle) continue;
    if (tr.last < 0 || v != tr.last) {
      tr.since_change = t;
      tr.partner_moved = 0;
    }
    const int p = partner_[c];
    if (p >= 0 && tracks_[static_cast<std::size_t>(p)].last >= 0) tr.partner_moved += std::abs(counts[static_cast<std::size_t>(p)] - tracks_[static_cast<std::size_t>(p)].last);
    if (t - tr.since_change >= s_.stuck_for && tr.partner_moved >= s_.stuck_partner_counts) {
      flags_[c] |= kStuck;
      if (problem.empty())
        problem = fmt::format("input channel {} ({}) is stuck at {}: unchanged for {:.0f} ms while the other side of the joint moved {} counts", c, in.name, v,
                              (t - tr.since_change) * 1e3, tr.partner_moved);
    }
  }
  // Remember this scan only after every partner comparison used the previous one.
  for (std::size_t c = 0; c < tracks_.size() && c < counts.size(); ++c) tracks_[c].last = counts[c];
  return problem;
}

double InputMonitor::fused_angle(int joint, std::span<const std::uint16_t> counts) {
  const auto& jc = map_.joints.at(static_cast<std::size_t>(joint));
  const double a = cal_.angle(joint, 0, counts[static_cast<std::size_t>(jc.angle[0])]);
  const double b = cal_.angle(joint, 1, counts[static_cast<std::size_t>(jc.angle[1])]);
  const bool off = std::abs(a - b) > s_.disagreement;
  disagree_[static_cast<std::size_t>(joint)] = off;
  disagreements_ += off;
  return 0.5 * (a + b);
}

}  // namespace blaberus::hardware
