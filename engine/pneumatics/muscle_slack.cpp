#include "pneumatics/muscle_slack.h"

#include <algorithm>
#include <limits>

#include "common/errors.h"

namespace blaberus::pneumatics {

std::vector<LineSlack> line_slack(const PneumaticModel& pm, std::span<const std::vector<double>> q,
                                  std::span<const std::vector<double>> p_gauge, std::span<const int> lines, std::size_t first) {
  if (q.size() != pm.joints.size() || p_gauge.size() != pm.lines.size())
    throw RunError("line_slack: the recorded angles or pressures do not match the robot's joints and lines");
  const std::size_t n = q.empty() ? 0 : q.front().size();
  std::vector<double> qk(q.size());
  std::vector<LineSlack> out;
  for (const int li : lines) {
    const auto& line = pm.lines.at(static_cast<std::size_t>(li));
    const auto& p = p_gauge[static_cast<std::size_t>(li)];
    LineSlack s{line.name, 0, 0, std::numeric_limits<double>::infinity()};
    std::size_t counted = 0, slack = 0, buckled = 0;
    for (std::size_t k = first; k < std::min(n, p.size()); ++k) {
      for (std::size_t j = 0; j < q.size(); ++j) qk[j] = k < q[j].size() ? q[j][k] : q[j].back();
      bool any_slack = false, any_buckled = false;
      for (const auto& m : line.muscles) {
        const auto& type = pm.types[static_cast<std::size_t>(m.type)];
        const double beyond = muscle_contraction(m, qk.data()) - free_contraction(type, pm.force_model, p[k]);
        if (beyond <= 0.0) continue;
        any_slack = true;
        any_buckled = any_buckled || (type.buckling && type.buckling_stiffness * beyond > type.collapse_force);
      }
      ++counted;
      slack += any_slack;
      buckled += any_buckled;
      s.min_gauge = std::min(s.min_gauge, p[k]);
    }
    if (counted > 0) {
      s.slack_share = static_cast<double>(slack) / static_cast<double>(counted);
      s.buckled_share = static_cast<double>(buckled) / static_cast<double>(counted);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace blaberus::pneumatics
