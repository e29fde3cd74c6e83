#pragma once
// The compiled, immutable robot model. Built once from a RobotConfig; nothing changes it
// during a run (run state lives elsewhere). A design variant is a different Model.
//
// Canonical orders (documented once, used everywhere):
//   legs:   RF, RM, RR, LF, LM, LR            (leg index 0..5)
//   joints: within a leg, proximal to distal as its chain names them
//           (front: gamma, beta, alpha, cf, ft; middle: beta, alpha, cf, ft; rear: beta, cf, ft);
//           the robot's joint index runs leg by leg in leg order (Robot V: 24 joints)
//   valves: joint-major, then flexor/extensor, then inlet/outlet (4 per joint; Robot V: 96)
// Angles: the engine convention is the seed's chapter 8 tables (figure 81): gamma measured from
// the lateral axis, CF from the line perpendicular to coxa II, FT from the line perpendicular to
// the femur. Left legs use the seed's sign rule: gamma, alpha, CF and FT are mirrored (negated),
// beta is not, so equal angles on both sides give mirror-image poses.
#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "dsl/robot_config.h"

namespace blaberus::model {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using dsl::Axis;
using dsl::Side;

struct Rotation {
  Axis axis = Axis::Z;
  int joint = -1;      // index into the leg's joint vector, or -1 for a fixed rotation
  double angle = 0.0;  // fixed angle, or the offset added to the joint angle [rad]
};

struct JointRom {
  double min = 0.0, max = 0.0;  // [rad], engine convention, this leg's own signs
  double mid() const { return 0.5 * (min + max); }
};

struct SegmentMass {
  std::string name;
  double mass = 0.0;         // [kg]
  bool has_inertia = false;
  Matrix3d inertia = Matrix3d::Zero();  // [kg m^2] at the centre of mass, segment frame
  std::string joint;                    // the joint it turns with ("" when the file names none)
  bool has_com = false;
  Vector3d com = Vector3d::Zero();      // [m] segment frame
};

struct LegModel {
  std::string name;  // "RF"
  std::string type;  // "front"
  Side side = Side::Right;
  int index = 0;              // canonical leg index
  int first_joint = 0;        // index of this leg's first joint in the robot's joint vector
  Vector3d attachment;        // BC joint in the body frame (already mirrored for left legs)
  // The right-side chain; left legs evaluate it with mirrored angles and mirror the result.
  std::vector<Rotation> c01, c12;
  Vector3d l1, l2, l3, l4;
  Vector3d l5 = Vector3d::Zero();     // the tarsus in the tibia's frame (zero: none)
  double tarsus_mass = 0.0;           // [kg], carried by the tibia's rigid body
  bool has_tarsus() const { return l5.squaredNorm() > 0.0; }
  Vector3d tibia_to_foot() const { return l4 + l5; }  // FT joint to foot, tibia frame
  double coxa_inclination = 0.0;      // [rad] angle of l1 behind the lateral axis
  std::vector<std::string> joints;    // names, canonical order
  std::vector<int> mirror_sign;       // per joint: -1 for z/x axes on left legs, else +1
  std::vector<Axis> joint_axis;
  std::vector<JointRom> rom;          // active ROM set, per joint
  std::vector<SegmentMass> segments;
  int dof() const { return static_cast<int>(joints.size()); }
  int joint_index(const std::string& name) const;  // -1 if the leg has no such joint
};

struct Model {
  std::string name;
  std::string rom_set;                 // the active ROM set
  std::vector<std::string> rom_sets;   // all sets in the file
  std::vector<LegModel> legs;          // canonical order
  double body_length = 0.0, body_width = 0.0, body_height = 0.0;
  double total_mass = 0.0;
  Eigen::Vector3d body_com = Eigen::Vector3d::Zero();  // the body's own (legs excluded), body frame [m]
  std::string fingerprint;             // geometry + active ROM + convention
  int joint_count() const;
  int valve_count() const { return 4 * joint_count(); }
  const LegModel& leg(const std::string& name) const;  // throws InputError naming the leg
  const LegModel* find_leg(const std::string& name) const;
};

inline constexpr std::array<const char*, 6> kLegOrder{"RF", "RM", "RR", "LF", "LM", "LR"};
inline constexpr const char* kAngleConventionId = "blaberus-robot5-ch8-v1";

// A leg type's chain (link vectors, fixed and joint rotations), joint names and ROM, without its
// place on the body: what an IK network for the type depends on (ik/weights_file.h).
std::string leg_fingerprint(const LegModel& leg);

// Compiles a robot description with the given ROM set ("" = its default). Geometry
// inconsistencies (vectors that disagree with the seed's tables, a ROM set missing a joint,
// min > max) are InputError naming the key; `sources` (key path -> file:line) makes them point
// at the file.
// `rom_key` is the key path that named `rom_set` (e.g. "workspace.rom"), for the error location.
Model compile_model(const dsl::RobotConfig& cfg, const std::string& rom_set = "",
                    const dsl::SourceMap* sources = nullptr, const std::string& rom_key = "");

Matrix3d rotation(Axis axis, double angle);

}  // namespace blaberus::model
