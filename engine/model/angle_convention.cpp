#include "model/angle_convention.h"

#include <cmath>
#include <numbers>

namespace blaberus::model {
namespace {

// Offsets o such that q_convention = q_engine + o, per joint, for a right-side leg.
std::vector<double> offsets(const LegModel& leg, AngleConvention c) {
  std::vector<double> o(leg.joints.size(), 0.0);
  if (c == AngleConvention::Engine) return o;
  const double half_pi = std::numbers::pi / 2;
  for (std::size_t j = 0; j < leg.joints.size(); ++j) {
    const auto& n = leg.joints[j];
    if (n == "gamma" && c != AngleConvention::Cockroach) {
      for (const auto& r : leg.c01)
        if (r.joint == static_cast<int>(j)) o[j] = r.angle;  // the lateral-axis offset, if any
    } else if (n == "cf") {
      if (c == AngleConvention::Yobotics) o[j] = std::atan2(-leg.l2.y(), -leg.l2.x());
      if (c == AngleConvention::Cockroach) o[j] = half_pi;
    } else if (n == "ft") {
      if (c == AngleConvention::Yobotics || c == AngleConvention::Cockroach) o[j] = -half_pi;
    }
  }
  return o;
}

std::vector<double> convert(const LegModel& leg, std::span<const double> q, AngleConvention c, double dir) {
  const auto o = offsets(leg, c);
  std::vector<double> out(q.begin(), q.end());
  for (std::size_t j = 0; j < out.size() && j < o.size(); ++j) {
    const double s = leg.mirror_sign[j];
    out[j] = s * (s * out[j] + dir * o[j]);
  }
  return out;
}

}  // namespace

std::vector<double> to_engine(const LegModel& leg, std::span<const double> q, AngleConvention from) {
  return convert(leg, q, from, -1.0);
}

std::vector<double> from_engine(const LegModel& leg, std::span<const double> q, AngleConvention to) {
  return convert(leg, q, to, +1.0);
}

}  // namespace blaberus::model
