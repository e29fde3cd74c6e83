#include "ik/grid.h"

#include <cmath>

#include "common/errors.h"

namespace blaberus::ik {

std::vector<Eigen::Vector3d> grid_targets(const GridBox& box, bool left) {
  if (!(box.spacing > 0)) throw InputError("grid spacing must be positive");
  std::array<int, 3> count{};
  for (int a = 0; a < 3; ++a) {
    const double span = box.max(a) - box.min(a);
    if (span < 0) throw InputError("grid box: min is above max on axis " + std::string(1, "xyz"[a]));
    count[static_cast<std::size_t>(a)] = static_cast<int>(std::floor(span / box.spacing + 1e-9)) + 1;
  }
  const double total = static_cast<double>(count[0]) * count[1] * count[2];
  if (total > 5e6) throw InputError("grid box has " + std::to_string(static_cast<long long>(total)) + " points; the limit is 5 million");
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(total));
  for (int i = 0; i < count[0]; ++i)
    for (int j = 0; j < count[1]; ++j)
      for (int k = 0; k < count[2]; ++k) {
        Eigen::Vector3d p = box.min + box.spacing * Eigen::Vector3d(i, j, k);
        if (left) p.y() = -p.y();
        out.push_back(p);
      }
  return out;
}

std::vector<GridPoint> solve_grid(const model::LegModel& leg, const GridBox& box, const MmpOptions& opts,
                                  const std::atomic<bool>* stop,
                                  const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto targets = grid_targets(box, leg.side == model::Side::Left);
  std::vector<GridPoint> out;
  out.reserve(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (stop && stop->load()) break;
    out.push_back({targets[i], solve_ik_mmp(leg, targets[i], opts)});
    if (progress && (i % 64 == 0 || i + 1 == targets.size())) progress(i + 1, targets.size());
  }
  return out;
}

}  // namespace blaberus::ik
