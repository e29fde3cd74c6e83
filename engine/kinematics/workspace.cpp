#include "kinematics/workspace.h"

#include <cmath>

namespace blaberus::kinematics {

std::vector<std::vector<double>> joint_grids(const LegModel& leg, const SweepOptions& opt) {
  std::vector<std::vector<double>> g;
  for (int j = 0; j < leg.dof(); ++j) {
    const auto& name = leg.joints[static_cast<std::size_t>(j)];
    auto it = opt.samples.find(name);
    const int n = it != opt.samples.end() ? it->second : opt.samples_per_joint;
    const auto& r = leg.rom[static_cast<std::size_t>(j)];
    std::vector<double> v;
    if (n <= 1 || r.max == r.min) {
      v.push_back(r.mid());
    } else {
      for (int i = 0; i < n; ++i) v.push_back(r.min + (r.max - r.min) * i / (n - 1));
    }
    g.push_back(std::move(v));
  }
  return g;
}

std::size_t sweep_size(const LegModel& leg, const SweepOptions& opt) {
  std::size_t n = 1;
  for (const auto& g : joint_grids(leg, opt)) n *= g.size();
  return n;
}

void sweep(const LegModel& leg, const SweepOptions& opt, const std::function<void(const WorkspaceSample&)>& visit,
           const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto grids = joint_grids(leg, opt);
  const std::size_t total = sweep_size(leg, opt);
  std::vector<std::size_t> idx(grids.size(), 0);
  WorkspaceSample s;
  s.q.resize(grids.size());
  for (std::size_t k = 0; k < total; ++k) {
    for (std::size_t j = 0; j < grids.size(); ++j) s.q[j] = grids[j][idx[j]];
    s.foot = foot_position(leg, s.q);
    visit(s);
    for (std::size_t j = grids.size(); j-- > 0;) {
      if (++idx[j] < grids[j].size()) break;
      idx[j] = 0;
    }
    if (progress && (k % 4096 == 0 || k + 1 == total)) progress(k + 1, total);
  }
}

std::uint64_t ReachableGrid::key(const Vector3d& p) const {
  // 21 bits per axis around the origin: +-1M cells, far beyond any leg at millimetre cells.
  auto c = [&](double v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell_)) + (1 << 20)) & 0x1fffff; };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

SliceExtent slice_x_extent(const std::vector<Vector3d>& cloud, double z0, std::optional<double> y0, double tol) {
  SliceExtent e;
  for (const auto& p : cloud) {
    if (std::abs(p.z() - z0) > tol) continue;
    if (y0 && std::abs(p.y() - *y0) > tol) continue;
    if (e.points == 0) e.x_min = e.x_max = p.x();
    e.x_min = std::min(e.x_min, p.x());
    e.x_max = std::max(e.x_max, p.x());
    ++e.points;
  }
  return e;
}

}  // namespace blaberus::kinematics
