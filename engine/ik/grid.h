#pragma once
// Reachable-point grids (seed section 3.2.2, figures 21-24): a Cartesian box of foot targets,
// each solved by MMP from the mid-range pose. They are the networks' training data.
#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <vector>

#include "ik/mmp.h"

namespace blaberus::ik {

struct GridBox {
  Eigen::Vector3d min, max;  // [m], right-side leg (left legs mirror y)
  double spacing = 0.0127;   // [m]
};

struct GridPoint {
  Eigen::Vector3d target;    // in the leg's BC frame
  IkResult result;
};

// Grid nodes from min toward max in steps of `spacing` (max included when it falls on the grid).
std::vector<Eigen::Vector3d> grid_targets(const GridBox& box, bool left = false);

// Solves every node; `progress(done, total)` may be empty; stops early (returning what is done)
// when `stop` is set.
std::vector<GridPoint> solve_grid(const model::LegModel& leg, const GridBox& box, const MmpOptions& opts,
                                  const std::atomic<bool>* stop = nullptr,
                                  const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace blaberus::ik
