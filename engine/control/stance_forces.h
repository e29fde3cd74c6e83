#pragma once
// Stance: the body's attitude and height from what Robot V measures, and the body's weight with a
// posture correction shared over the stance feet.
//
// Attitude and height: forward kinematics of the stance legs' measured angles puts each stance foot
// in the body frame; a least-squares plane through them is the ground under the robot as the body
// sees it. Its normal (pointing from the ground to the body) gives roll and pitch, and the centre
// of mass's distance to the plane the height. Three stance feet at least, not on one line.
//
// Distribution: the wanted force along the ground normal, F, and moments about the centre of
// mass's two horizontal axes, M, shared among the stance feet as normal forces f_i, the smallest
// sum of squares that meets all three (a least-norm solution), each foot at least `min_force`
// (active set: a foot that would fall below is held there and the rest solve again). A tangential
// force demand (propulsion, none by default) is shared in proportion to the normal forces and cut
// to the friction cone |f_t| <= mu f_n. The forces are what the ground pushes on the feet, body
// frame.
#include <Eigen/Core>
#include <span>
#include <vector>

namespace blaberus::control {

struct BodyEstimate {
  bool valid = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // ground normal, body frame, towards the body
  double height = 0;                                  // [m] centre of mass above the plane
  double roll = 0, pitch = 0;  // [rad] the body turned by Ry(pitch) Rx(roll) against the plane (right hand: roll > 0 lifts the left side)
};

// feet: every leg's foot in the body frame; stance: which of them stand; com: body frame.
BodyEstimate body_from_stance_feet(std::span<const Eigen::Vector3d> feet, std::span<const char> stance, const Eigen::Vector3d& com);

struct WrenchDemand {
  double normal_force = 0;                           // [N] along the ground normal
  double roll_moment = 0, pitch_moment = 0;          // [N m] about the body's x and y through the centre of mass
  Eigen::Vector2d tangential = Eigen::Vector2d::Zero();  // [N] along the body's x, y projected on the ground
};

struct DistributionSettings {
  double friction = 0.6;
  double min_force = 2.0;  // [N] per stance foot
};

struct FootForces {
  std::vector<Eigen::Vector3d> force;  // per leg [N], body frame; zero on swing legs
  bool met = true;  // false when the feet (fewer than three, or on one line, or held at min_force) cannot give the demand
};

// `out.force` is resized to feet.size(); no allocation when it already has that size.
void distribute_forces(std::span<const Eigen::Vector3d> feet, std::span<const char> stance, const Eigen::Vector3d& com,
                       const BodyEstimate& body, const WrenchDemand& demand, const DistributionSettings& s, FootForces& out);

}  // namespace blaberus::control
