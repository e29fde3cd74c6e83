#pragma once
// Workspace sweeps: every joint over its range of motion on a grid, the foot point cloud, its
// extents, and a reachable-cell grid for later use by inverse kinematics.
#include <functional>
#include <map>
#include <optional>
#include <unordered_set>
#include <vector>

#include "kinematics/forward.h"

namespace blaberus::kinematics {

struct SweepOptions {
  int samples_per_joint = 13;
  std::map<std::string, int> samples;  // per-joint override
};

struct WorkspaceSample {
  std::vector<double> q;
  Vector3d foot;  // BC frame
};

struct Extents {
  Vector3d min = Vector3d::Constant(std::numeric_limits<double>::infinity());
  Vector3d max = Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void add(const Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return !(min.x() <= max.x()); }
};

// Samples of each joint: evenly spaced over [min, max], ends included.
std::vector<std::vector<double>> joint_grids(const LegModel& leg, const SweepOptions& opt);

// Calls `visit` for every grid point (joint-major, last joint fastest). `progress(done, total)`
// is called now and then.
void sweep(const LegModel& leg, const SweepOptions& opt, const std::function<void(const WorkspaceSample&)>& visit,
           const std::function<void(std::size_t, std::size_t)>& progress = {});

std::size_t sweep_size(const LegModel& leg, const SweepOptions& opt);

// Cells of a cubic grid (edge `cell`) that hold at least one swept foot point.
class ReachableGrid {
 public:
  explicit ReachableGrid(double cell) : cell_(cell) {}
  void add(const Vector3d& p) { cells_.insert(key(p)); }
  bool contains(const Vector3d& p) const { return cells_.count(key(p)) > 0; }
  std::size_t size() const { return cells_.size(); }
  double cell() const { return cell_; }

 private:
  double cell_;
  std::unordered_set<std::uint64_t> cells_;
  std::uint64_t key(const Vector3d& p) const;
};

// The x extent of the cloud inside a horizontal slice |z - z0| <= tol (and |y - y0| <= tol).
struct SliceExtent {
  std::size_t points = 0;
  double x_min = 0, x_max = 0;
};
SliceExtent slice_x_extent(const std::vector<Vector3d>& cloud, double z0, std::optional<double> y0, double tol);

}  // namespace blaberus::kinematics
