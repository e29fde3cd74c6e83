#pragma once
// Where the robot's weight sits and how safely a tripod carries it: the whole robot's centre of
// mass at a pose, and the static stability margin of a support polygon (the distance from the
// centre of mass's ground projection to the nearest edge of the feet's convex hull; negative
// outside it, where the robot tips). The seed (chapter 1) puts Robot V's centre of mass over the
// rear legs' BC joints, as in the animal; these numbers let a run show whether it does.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/model.h"
#include "sim/robot_dynamics.h"

namespace blaberus::sim {

// The whole robot's centre of mass in the body frame at joint angles q (robot joint order) [m].
Eigen::Vector3d robot_com(const model::Model& model, const RobotDynamics& rd, const std::vector<double>& q);
// The same from links already placed at q (place_links()).
Eigen::Vector3d robot_com(const RobotDynamics& rd, const std::vector<LinkPlacement>& placed);

// Every foot in the body frame at joint angles q, leg order [m].
std::vector<Eigen::Vector3d> feet_in_body(const model::Model& model, const std::vector<double>& q);

// Signed distance [m] of point p from the boundary of the convex hull of `support` (x, y only):
// positive inside, negative outside. Fewer than three points: -infinity (no area to stand on).
double support_margin(const std::vector<Eigen::Vector2d>& support, const Eigen::Vector2d& p);

struct TripodMargin {
  std::string legs;  // "RF LM RR"
  double margin = 0; // [m], support_margin of the COM over that tripod's feet
};

// Both tripods' margins at pose q (the body level): the tripod gait stands on one at a time.
std::vector<TripodMargin> tripod_margins(const model::Model& model, const RobotDynamics& rd, const std::vector<double>& q);

}  // namespace blaberus::sim
