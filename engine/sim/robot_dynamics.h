#pragma once
// The rigid-body description of a robot for a physics engine, derived from the compiled Model:
// one link per joint (link i turns with joint i, in the robot's joint order), each with its
// pivot, axis, mass, centre of mass and principal inertia, all in the body frame at q = 0.
// Nothing here knows Bullet; the Bullet world is built from this (sim/bullet_world.h), and the
// inverse statics and the tests read it too.
//
// Axes and pivots are taken from the model's own forward kinematics (the foot's motion under a
// small change of each joint), so a positive physics joint angle is a positive model angle on
// every leg, left legs included, and a link's pose in the physics engine matches FK exactly.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "dsl/archive.h"
#include "model/model.h"

namespace blaberus::sim {

struct LinkDynamics {
  std::string name;        // the joint's name, "RF.alpha"
  std::string segment;     // the segment (table 8 row) that turns with it, "coxa"
  std::string part;        // the drawn segment it is, for contact reports: "coxa_II", "femur"
  int leg = 0;             // leg index
  int parent = -1;         // link index of the parent, -1 for the body
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  // joint position [m]
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit joint axis
  Eigen::Vector3d end = Eigen::Vector3d::Zero();    // where the link's segment ends (next pivot, the foot or the tarsus) [m]
  bool has_tarsus = false;                          // the tibia's link carrying a tarsus, from `end` to `tip`
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();    // with a tarsus: the foot, where the rigid body ends [m]
  double tarsus_mass = 0;                           // [kg] of `mass`, a rod from `end` to `tip`
  double mass = 0;                                  // [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();    // [m]
  Eigen::Matrix3d principal = Eigen::Matrix3d::Identity();  // columns: principal axes (a proper rotation)
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();        // principal moments at the COM [kg m^2]
  bool inertia_assumed = false;  // table 8 gives none: a uniform rod along the segment
  double lower = 0, upper = 0;   // joint limits (active ROM set) [rad]
};

struct FootDynamics {
  int link = -1;                                  // the tibia link carrying the foot
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // foot point at q = 0, body frame [m]
};

struct RobotDynamics {
  double body_mass = 0;                           // [kg]
  Eigen::Vector3d body_com = Eigen::Vector3d::Zero();  // the body's own centre of mass, body frame [m]
  Eigen::Vector3d body_inertia = Eigen::Vector3d::Zero();  // principal, body axes [kg m^2]
  Eigen::Vector3d body_half_extents = Eigen::Vector3d::Zero();  // the body box [m]
  std::vector<LinkDynamics> links;                // robot joint order
  std::vector<FootDynamics> feet;                 // leg order
  double total_mass() const;
};

// Radius of the rod a segment without an inertia tensor is taken as.
inline constexpr double kRodRadius = 0.375 * 0.0254;

// InputError (naming robot.legs.<type>.segments) when a joint has no segment naming it, a segment
// names a joint twice, an inertia tensor is not physical, or the legs weigh more than the robot.
RobotDynamics robot_dynamics(const model::Model& model, const dsl::SourceMap* sources = nullptr);

// Body-frame positions of every link's COM and pivot at joint angles q (whole-robot vector),
// the body at the origin: what the inverse statics and the tests need.
struct LinkPlacement {
  Eigen::Vector3d pivot, axis, com;
};
std::vector<LinkPlacement> place_links(const model::Model& model, const RobotDynamics& rd, const std::vector<double>& q);

}  // namespace blaberus::sim
