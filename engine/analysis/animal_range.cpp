#include "analysis/animal_range.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace blaberus::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool known(const AngleRange& r) { return std::isfinite(r.min) && std::isfinite(r.max); }

}  // namespace

SweptRange swept_range(const std::vector<double>& t, const std::vector<double>& q, double t0, double t1) {
  SweptRange s{{kNaN, kNaN}, 0};
  const std::size_t n = std::min(t.size(), q.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (!(t[k] >= t0 && t[k] <= t1) || !std::isfinite(q[k])) continue;
    if (s.samples == 0) s.range = {q[k], q[k]};
    s.range.min = std::min(s.range.min, q[k]);
    s.range.max = std::max(s.range.max, q[k]);
    ++s.samples;
  }
  return s;
}

RangeShortfall range_shortfall(const AngleRange& robot, const AngleRange& animal, double tolerance) {
  RangeShortfall r;
  if (!known(robot) || !known(animal)) return {kNaN, kNaN, kNaN, false};
  r.short_low = std::max(0.0, robot.min - animal.min);
  r.short_high = std::max(0.0, animal.max - robot.max);
  const double width = animal.max - animal.min;
  const double overlap = std::min(robot.max, animal.max) - std::max(robot.min, animal.min);
  // A point-like animal range is either inside the robot's range or not.
  if (width <= 0) r.coverage = overlap >= 0 ? 1.0 : 0.0;
  else r.coverage = std::clamp(overlap / width, 0.0, 1.0);
  r.short_of = r.short_low > tolerance || r.short_high > tolerance;
  return r;
}

std::vector<AnimalRangeRow> animal_range_table(const std::vector<double>& t, const std::vector<JointAngles>& joints, double t0,
                                               double t1, double tolerance) {
  std::vector<AnimalRangeRow> rows;
  for (const auto& j : joints) {
    AnimalRangeRow r;
    r.joint = j.joint;
    r.animal = j.animal;
    r.reference = j.reference;
    const auto measured = j.q ? swept_range(t, *j.q, t0, t1) : SweptRange{{kNaN, kNaN}, 0};
    r.measured = measured.range;
    r.samples = measured.samples;
    r.commanded = j.q_des ? swept_range(t, *j.q_des, t0, t1).range : AngleRange{kNaN, kNaN};
    r.shortfall = range_shortfall(r.measured, r.animal, tolerance);
    rows.push_back(std::move(r));
  }
  return rows;
}

int joints_short(const std::vector<AnimalRangeRow>& rows) {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const AnimalRangeRow& r) { return r.shortfall.short_of; }));
}

}  // namespace blaberus::analysis
