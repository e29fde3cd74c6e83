#include "gait/path_check.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "ik/mmp.h"

namespace blaberus::gait {

WorkspaceCheck::WorkspaceCheck(const model::LegModel& leg, double margin_rad) : leg_(&leg), widened_(leg), margin_(margin_rad) {
  for (auto& r : widened_.rom) {
    r.min -= margin_rad;
    r.max += margin_rad;
  }
}

ReachResult WorkspaceCheck::check(const Eigen::Vector3d& p) const {
  ik::MmpOptions opts;
  opts.tolerance = 1e-4 * 0.0254;
  ReachResult best;
  best.excess = std::numeric_limits<double>::infinity();
  auto consider = [&](const ik::IkResult& r) {
    if (!(r.error < opts.tolerance)) return;
    const auto [joint, excess] = ik::rom_violation(*leg_, {r.q.data(), static_cast<std::size_t>(r.q.size())});
    if (excess < best.excess) {
      best.excess = excess;
      best.joint = joint;
    }
  };
  consider(ik::solve_ik_mmp(*leg_, p, opts));
  if (best.excess > 1e-9) {
    // The widened leg's stiffness is its own; the solution is judged against the true ROM.
    consider(ik::solve_ik_mmp(widened_, p, opts));
  }
  if (best.excess <= 1e-9) {
    best.reach = Reach::Inside;
    best.excess = 0;
    best.joint = -1;
  } else if (best.excess <= margin_ + 1e-9) {
    best.reach = Reach::InMargin;
  } else {
    best.reach = Reach::Beyond;
    if (!std::isfinite(best.excess)) best.joint = -1;
  }
  return best;
}

std::string PathIssue::str() const {
  const double in = 0.0254;
  std::string need;
  if (joint.empty() || !std::isfinite(result.excess))
    need = "no pose within the ROM plus margin reaches it";
  else
    need = fmt::format("needs {} {:.2f} deg outside its ROM", joint, result.excess * 180 / std::numbers::pi);
  return fmt::format("leg {}: point {} of the {}, at ({:.3f}, {:.3f}, {:.3f}) in: {}", leg, index, what, point.x() / in, point.y() / in,
                     point.z() / in, need);
}

void check_points(const WorkspaceCheck& ws, const std::vector<Eigen::Vector3d>& points, const std::string& what,
                  PathReport& report) {
  std::optional<PathIssue> worst;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ReachResult r = ws.check(points[i]);
    if (r.reach == Reach::Inside) continue;
    PathIssue issue{ws.leg().name, static_cast<int>(i), points[i], r, "", what};
    if (r.joint >= 0 && std::isfinite(r.excess)) issue.joint = ws.leg().name + "." + ws.leg().joints[static_cast<std::size_t>(r.joint)];
    if (r.reach == Reach::Beyond) {
      if (!report.error) report.error = issue;
      return;
    }
    if (!worst || r.excess > worst->result.excess) worst = issue;
  }
  if (worst) report.warnings.push_back(*worst);
}

namespace {
bool usable(const WorkspaceCheck& ws, const FootPath& path, double start) {
  if (ws.check(path.stance_point(start)).reach == Reach::Beyond) return false;
  for (const auto& p : swing_points(path, start, 16))
    if (ws.check(p).reach == Reach::Beyond) return false;
  return true;
}
}  // namespace

PepRange pep_range(const WorkspaceCheck& ws, const FootPath& path, double min_stroke, double step, double reach_back) {
  PepRange r{path.pep, std::max(path.pep, path.aep - min_stroke)};
  while (r.hi > path.pep && !usable(ws, path, r.hi)) r.hi = std::max(path.pep, r.hi - 4 * step);
  for (double x = path.pep - step; x >= path.pep - reach_back - 1e-12; x -= step) {
    if (!usable(ws, path, x)) break;
    r.lo = x;
  }
  return r;
}

}  // namespace blaberus::gait
