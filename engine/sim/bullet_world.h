#pragma once
// A RobotDynamics as a Bullet Featherstone btMultiBody (Debian's float64 build) in a
// btMultiBodyDynamicsWorld with the ground: the physics and nothing else. Muscles, control,
// sensors and run modes live in the plant (sim/bullet_plant.h); this class takes joint torques
// and external forces and steps.
//
// Link frames sit on each link's principal axes at its centre of mass (btMultiBody takes a
// diagonal inertia), so table 8's products of inertia are kept exactly, not dropped. Bullet's
// hidden defaults (damping, impulse and velocity caps) are always set from the options.
#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sim/robot_dynamics.h"

class btCollisionShape;
class btTransform;

namespace blaberus::sim {

// A static ground shape and where it is (the terrain supplies these); owned by the caller.
struct GroundPiece {
  btCollisionShape* shape = nullptr;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

struct BulletWorldOptions {
  double gravity = 9.80665;          // [m/s^2], along -z
  bool fixed_base = false;           // air walking: the body is held
  double linear_damping = 0.04;      // Bullet's own defaults, stated
  double angular_damping = 0.04;
  double max_applied_impulse = 1000;      // [N s] per constraint row and step
  double max_coordinate_velocity = 100;   // [rad/s]
  bool joint_limits = true;          // the active ROM set as hard limits
  int solver_iterations = 10;
  // Viscous friction of every joint [N m s/rad]: an explicit torque, or solved inside the step where
  // the joint's effective inertia is too small for that (sim/joint_damping_constraint.h).
  double joint_damping = 0;
  double foot_radius = 0.0032;       // [m]
  double foot_friction = 0.6;
  bool feet_collide = true;          // false: the feet meet the ground through an external model
  double segment_radius = 0.25 * 0.0254;  // collision capsules of the segments [m]
  double segment_friction = 0.5;
  double ground_friction = 1.0;      // Bullet multiplies the two surfaces' coefficients
  // The seed's ground (sim/foot_ground_contact.h): foot_stiffness > 0 makes the foot colliders'
  // contacts compliant. Bullet's solver sets each contact row's ERP = dt k / (dt k + c) and
  // CFM = 1 / (dt k + c), which solves F = k depth(t + dt) + c v(t + dt): the spring and damper at
  // the end of the step, backward Euler, stable for any k and c. The tibia's capsule shares the
  // compliance (Bullet sets it per collider); the body and the other segments stay rigid.
  double foot_stiffness = 0;         // [N/m]; 0: Bullet's rigid contact
  double foot_damping = 0;           // [N s/m]
  // Two friction directions per contact with Bullet's implicit cone: isotropic Coulomb friction.
  // Off, Bullet's multibody solver makes one friction row per contact point, along a direction
  // fixed by the normal (btPlaneSpace1), and a foot slides freely across it.
  bool friction_cone = false;
};

// Contacts of the last step.
struct PartContact {
  int link = -1;  // -1: the body
  double force = 0;
};
struct ContactReading {
  std::vector<char> foot_touching;          // per leg
  std::vector<double> foot_normal_force;    // per leg [N], from the solver's impulses
  std::vector<PartContact> parts;           // segments other than the feet, and the body
};

class BulletWorld {
 public:
  BulletWorld(const RobotDynamics& rd, const BulletWorldOptions& options, const std::vector<GroundPiece>& ground);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  int link_count() const { return static_cast<int>(rd_.links.size()); }
  const RobotDynamics& dynamics() const { return rd_; }

  // The body (origin = its centre of mass) in the world, joint angles and rates.
  void set_state(const Eigen::Isometry3d& body, std::span<const double> q, std::span<const double> qdot = {});
  // Zeroes every velocity, base included.
  void stop_motion();

  // One step of dt with these joint torques [N m], a force at the body's centre of mass and,
  // per leg, a force at the foot point (world frame; empty when none).
  void step(double dt, std::span<const double> joint_torque, const Eigen::Vector3d& body_force,
            std::span<const Eigen::Vector3d> foot_force = {});

  double q(int link) const;
  double qdot(int link) const;
  Eigen::Isometry3d body_pose() const;
  Eigen::Vector3d body_velocity() const;
  Eigen::Vector3d body_angular_velocity() const;
  Eigen::Vector3d link_com(int link) const;              // world [m]
  Eigen::Vector3d foot_position(int leg) const;          // world [m]
  Eigen::Vector3d point_on_link(int link, const Eigen::Vector3d& body_frame_point_at_zero) const;
  const ContactReading& contacts() const { return contacts_; }

 private:
  void build_multibody();
  void add_colliders();
  void read_contacts(double dt);
  void review_joint_damping(double dt);
  void set_damping_row(int joint, bool implicit);
  Eigen::Vector3d link_point(int link, const Eigen::Vector3d& in_principal_frame) const;

  RobotDynamics rd_;
  BulletWorldOptions o_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ContactReading contacts_;
};

}  // namespace blaberus::sim
