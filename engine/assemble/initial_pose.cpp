#include "assemble/initial_pose.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "kinematics/forward.h"

namespace blaberus::assemble {

int outward_sign(const model::LegModel& leg, std::span<const double> leg_q, int joint) {
  // The sign of d|x_foot| / dq (body frame) by a central difference: a small turn either way.
  constexpr double h = 1e-5;
  auto foot_x = [&](double dq) {
    std::vector<double> q(leg_q.begin(), leg_q.end());
    q[static_cast<std::size_t>(joint)] += dq;
    return leg.attachment.x() + kinematics::foot_position(leg, q).x();
  };
  const double x0 = foot_x(0), slope = (foot_x(h) - foot_x(-h)) / (2 * h);  // [m], [m/rad]
  // Within 1 mm of the middle, or under 1 mm per radian along x, no direction is outward.
  if (std::abs(x0) < 1e-3 || std::abs(slope) < 1e-3) return 0;
  return (slope > 0) == (x0 > 0) ? 1 : -1;
}

std::vector<double> offset_pose(const model::Model& model, std::vector<double> q, const std::map<std::string, double>& offsets,
                                OffsetProblem* problem) {
  constexpr double kRadPerDeg = std::numbers::pi / 180;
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
        fail(name, fmt::format("leg {}: at this pose turning {} moves the foot neither away from nor toward the body's middle "
                               "(x = 0), so the offset's sign means nothing there", leg.name, name));
        return q;
      }
      double& a = out[first + static_cast<std::size_t>(j)];
      a += sign * offset;
      const auto& rom = leg.rom[static_cast<std::size_t>(j)];
      if (a < rom.min - 1e-9 || a > rom.max + 1e-9) {
        fail(name, fmt::format("{}.{} would be {:.2f} deg, outside its ROM {:.2f}..{:.2f} deg (set '{}')", leg.name, name, a / kRadPerDeg,
                               rom.min / kRadPerDeg, rom.max / kRadPerDeg, model.rom_set));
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
