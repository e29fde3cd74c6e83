#include "assemble/initial_pose.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "kinematics/forward.h"

namespace blaberus::assemble {

int outward_sign(const model::LegModel& leg, std::span<const double> leg_q, int joint) {
  // The sign of d|foot_xy - 0| / dq by a central difference: a small turn either way.
  constexpr double h = 1e-5;
  auto distance = [&](double dq) {
    std::vector<double> q(leg_q.begin(), leg_q.end());
    q[static_cast<std::size_t>(joint)] += dq;
    const Eigen::Vector3d p = leg.attachment + kinematics::foot_position(leg, q);
    return std::hypot(p.x(), p.y());
  };
  const double slope = (distance(h) - distance(-h)) / (2 * h);  // [m/rad]
  // Below 1 mm per radian the foot goes round the origin: no direction is outward.
  if (std::abs(slope) < 1e-3) return 0;
  return slope > 0 ? 1 : -1;
}

std::vector<double> offset_pose(const model::Model& model, std::vector<double> q, const std::map<std::string, double>& offsets,
                                OffsetProblem* problem) {
  constexpr double kDeg = std::numbers::pi / 180;
  auto fail = [&](const std::string& joint, std::string msg) {
    if (problem) *problem = {joint, std::move(msg)};
  };
  std::vector<double> out = q;
  for (const auto& [name, offset] : offsets) {
    bool any = false;
    for (const auto& leg : model.legs) {
      const int j = leg.joint_index(name);
      if (j < 0) continue;
      any = true;
      const auto first = static_cast<std::size_t>(leg.first_joint);
      const std::span<const double> lq(q.data() + first, static_cast<std::size_t>(leg.dof()));
      const int sign = outward_sign(leg, lq, j);
      if (sign == 0) {
        fail(name, fmt::format("leg {}: turning {} does not move the foot toward or away from the body's centre at this pose, so "
                               "the offset's sign means nothing there", leg.name, name));
        return q;
      }
      double& a = out[first + static_cast<std::size_t>(j)];
      a += sign * offset;
      const auto& rom = leg.rom[static_cast<std::size_t>(j)];
      if (a < rom.min - 1e-9 || a > rom.max + 1e-9) {
        fail(name, fmt::format("{}.{} would be {:.2f} deg, outside its ROM {:.2f}..{:.2f} deg (set '{}')", leg.name, name, a / kDeg,
                               rom.min / kDeg, rom.max / kDeg, model.rom_set));
        return q;
      }
    }
    if (!any) {
      fail(name, fmt::format("no leg of {} has a joint '{}'", model.name, name));
      return q;
    }
  }
  return out;
}

}  // namespace blaberus::assemble
