#pragma once
// One leg's online IK, whichever method the scenario chose: the network (one forward pass) or
// MMP warm-started from the previous solution (exact, about ten times slower).
#include <optional>

#include "ik/mmp.h"
#include "ik/weights_file.h"

namespace blaberus::ik {

class LegSolver {
 public:
  static LegSolver mmp(const model::LegModel& leg, MmpOptions opts);
  static LegSolver network(const model::LegModel& leg, NetworkWeights w);

  // Joint angles for a foot target in the leg's BC frame. MMP reports its status in
  // last_status(); the network always answers (status Ok) and is checked by the caller's FK.
  JointVector solve(const Eigen::Vector3d& target);
  IkStatus last_status() const { return status_; }
  const model::LegModel& leg() const { return *leg_; }
  bool is_network() const { return net_.has_value(); }

 private:
  explicit LegSolver(const model::LegModel& leg) : leg_(&leg) {}
  const model::LegModel* leg_;
  MmpOptions opts_;
  std::optional<NetworkIk> net_;
  std::optional<JointVector> previous_;
  IkStatus status_ = IkStatus::Ok;
};

}  // namespace blaberus::ik
