#pragma once
// The robot description as written in scenarios/robots/*.yaml (typed, SI). The model compile
// step (engine/model) turns it into the immutable Model; nothing here is used during a run.
//
// Each leg type (front, middle, rear) is described once, for the right side; the left legs are
// its mirror image in the body's x-z plane. Its forward kinematics is the seed's (appendix):
//   p_foot = C01 (l1 + C12 (l2 + Rz(cf) (l3 + Rz(ft) l4)))
// with C01 the `coxa_I_rotations`, C12 the `coxa_II_rotations`, l1 = coxa I, l2 = coxa II,
// l3 = femur (perpendicular to coxa II at cf = 0), l4 = tibia (perpendicular to the femur at ft = 0).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dsl/archive.h"
#include "dsl/mesh_config.h"
#include "dsl/pneumatics_config.h"

namespace blaberus::dsl {

enum class Axis { X, Y, Z };
template <>
struct EnumNames<Axis> {
  static constexpr std::array names{std::pair{Axis::X, "x"}, std::pair{Axis::Y, "y"}, std::pair{Axis::Z, "z"}};
};

enum class GammaZero { LateralAxis, Coxa };
template <>
struct EnumNames<GammaZero> {
  static constexpr std::array names{std::pair{GammaZero::LateralAxis, "lateral_axis"}, std::pair{GammaZero::Coxa, "coxa"}};
};

enum class Side { Right, Left };
template <>
struct EnumNames<Side> {
  static constexpr std::array names{std::pair{Side::Right, "right"}, std::pair{Side::Left, "left"}};
};

using Vec3L = std::array<Length, 3>;

// One rotation in a chain: about a body-fixed axis of the current frame, either a joint or a
// fixed angle.
struct RotationConfig {
  Axis axis = Axis::Z;
  std::string joint;           // name of the joint ("gamma"), or empty for a fixed rotation
  std::optional<Angle> angle;  // a fixed rotation's angle
  template <class A>
  void visit(A& a) {
    a.field("axis", axis, "rotation axis of the current frame: x | y | z", {.required = true});
    a.field("joint", joint, "joint name for a moving rotation (gamma, beta, alpha); omit for a fixed one");
    a.field("angle", angle, "angle of a fixed rotation", {.min = "-360 deg", .max = "360 deg"});
  }
};

struct InertiaConfig {
  InertiaQ xx, yy, zz, xy, xz, yz;
  template <class A>
  void visit(A& a) {
    a.field("xx", xx, "moment of inertia about the segment's x axis, at its centre of mass", {.required = true, .min = "0 kg*m^2", .max = "100 kg*m^2"});
    a.field("yy", yy, "moment of inertia about y", {.required = true, .min = "0 kg*m^2", .max = "100 kg*m^2"});
    a.field("zz", zz, "moment of inertia about z", {.required = true, .min = "0 kg*m^2", .max = "100 kg*m^2"});
    a.field("xy", xy, "product of inertia xy", {.min = "-100 kg*m^2", .max = "100 kg*m^2"});
    a.field("xz", xz, "product of inertia xz", {.min = "-100 kg*m^2", .max = "100 kg*m^2"});
    a.field("yz", yz, "product of inertia yz", {.min = "-100 kg*m^2", .max = "100 kg*m^2"});
  }
};

struct SegmentConfig {
  Mass mass;
  std::optional<InertiaConfig> inertia;
  std::string joint;            // the joint this segment turns with (its rigid body in dynamics)
  std::optional<Vec3L> com;     // centre of mass in the segment's frame
  std::string note;
  template <class A>
  void visit(A& a) {
    a.field("mass", mass, "segment mass (lb is pound-mass)", {.required = true, .min = "0 kg", .max = "1000 kg"});
    a.field("inertia", inertia, "inertia tensor in the segment's frame, at its centre of mass");
    a.field("joint", joint, "the joint this segment turns with (gamma, beta, alpha, cf, ft): its rigid body in the dynamics");
    a.field("com", com, "centre of mass in the segment's frame (origin at that joint, axes as meshes/README.md); default: the middle of the segment", {.min = "-5 m", .max = "5 m"});
    a.field("note", note, "where the numbers come from");
  }
};

// A tarsus below the tibia (seed 9.6: the animal's gives it elevation and grip). Rigid with the
// tibia: no joint, the foot moves to its end.
struct TarsusConfig {
  Length length;
  Angle angle{0};
  Mass mass{0};
  template <class A>
  void visit(A& a) {
    a.field("length", length, "tarsus length, from the tibia's end to the foot", {.required = true, .min = "0 m", .max = "5 m"});
    a.field("angle", angle, "tarsus direction from the tibia's line, about the FT axis (positive as FT turns); 0: straight on", {.min = "-90 deg", .max = "90 deg"});
    a.field("mass", mass, "tarsus mass, carried by the tibia's rigid body (a uniform rod along the tarsus)", {.min = "0 kg", .max = "1000 kg"});
  }
};

struct LegTypeConfig {
  Vec3L attachment{};                       // BC joint in the body frame, right-side leg
  std::vector<RotationConfig> coxa_I_rotations;
  Vec3L coxa_I{};                           // l1 in the frame after coxa_I_rotations
  std::optional<Angle> coxa_inclination;    // rotates l1 to this angle behind the lateral axis
  GammaZero gamma_zero = GammaZero::Coxa;
  std::vector<RotationConfig> coxa_II_rotations;
  Vec3L coxa_II{};                          // l2
  Length femur, tibia;                      // |l3|, |l4|
  std::optional<std::array<Length, 4>> table_lengths;  // the seed's segment table, for a check
  std::optional<TarsusConfig> tarsus;      // none by default
  std::map<std::string, SegmentConfig> segments;
  template <class A>
  void visit(A& a) {
    a.field("attachment", attachment, "BC joint position in the body frame for the right-side leg; the left is mirrored", {.required = true, .min = "-5 m", .max = "5 m"});
    a.field("coxa_I_rotations", coxa_I_rotations, "rotations before coxa I (C01), proximal first", {.required = true});
    a.field("coxa_I", coxa_I, "coxa I vector l1 (right side)", {.required = true, .min = "-5 m", .max = "5 m"});
    a.field("coxa_inclination", coxa_inclination,
            "angle of coxa I behind the lateral axis in the top view; when set, l1 keeps its length and takes this direction",
            {.min = "-180 deg", .max = "180 deg"});
    a.field("gamma_zero", gamma_zero, "what gamma = 0 means: lateral_axis (coxa I along the lateral axis, the seed's chapter 8 tables) | coxa (the designed coxa direction)");
    a.field("coxa_II_rotations", coxa_II_rotations, "rotations between coxa I and coxa II (C12)");
    a.field("coxa_II", coxa_II, "coxa II vector l2 (right side)", {.required = true, .min = "-5 m", .max = "5 m"});
    a.field("femur", femur, "femur length |l3|", {.required = true, .min = "0 m", .max = "5 m"});
    a.field("tibia", tibia, "tibia length |l4|", {.required = true, .min = "0 m", .max = "5 m"});
    a.field("table_lengths", table_lengths, "segment lengths L1..L4 as the seed's tables give them; the compile step checks the vectors agree", {.min = "0 m", .max = "5 m"});
    a.field("tarsus", tarsus, "a tarsus segment below the tibia, rigid with it (none by default): the foot sits at its end");
    a.field("segments", segments, "mass properties per segment (seed table 8)");
  }
};

using JointRange = std::array<Angle, 2>;
using LegRom = std::map<std::string, JointRange>;  // joint -> [min, max]
using RomSet = std::map<std::string, LegRom>;      // leg (RF, LM, ...) -> joints

struct BodyConfig {
  Length length;
  Mass total_mass;
  Length width{10 * 0.0254}, height{3 * 0.0254};
  std::optional<Vec3L> com;  // the body's own centre of mass, body frame; default: the origin
  template <class A>
  void visit(A& a) {
    a.field("length", length, "body length", {.min = "0 m", .max = "10 m"});
    a.field("total_mass", total_mass, "mass of the whole robot", {.min = "0 kg", .max = "10000 kg"});
    a.field("width", width, "body width (dynamics: the body is a box of length x width x height)", {.min = "1 mm", .max = "10 m"});
    a.field("height", height, "body thickness (dynamics: the height of the body box)", {.min = "1 mm", .max = "10 m"});
    a.field("com", com, "centre of mass of the body without its legs (frame, valves, manifolds, hoses), body frame [x, y, z]; default: the body origin, level with the BC joints",
            {.min = "-5 m", .max = "5 m"});
  }
};

// The robot's joint angle sensors (`sensors:` of a robot file): where their calibration lives.
// A robot without one gets the sensor model's generic span (dynamics.sensors.calibration_margin).
struct RobotSensorsConfig {
  std::string calibration;  // CSV file (model/joint_calibration.h), relative to the robot file
  std::string check_rom;    // ROM set the calibration must cover; empty: the robot's default_rom
  Angle rom_tolerance{0};
  bool rezero = true;       // shift a joint's offset when the run's ROM lies beyond its span
  template <class A>
  void visit(A& a) {
    a.field("calibration", calibration, "joint angle sensor calibration (CSV: index,label,joint,b,m,convention,note; count = b + m * degrees), relative to this file");
    a.field("check_rom", check_rom, "ROM set whose every joint must read inside the A/D's counts; default: default_rom");
    a.field("rom_tolerance", rom_tolerance, "how far a ROM end may lie beyond the A/D's span (the reading saturates there)", {.min = "0 deg", .max = "30 deg"});
    a.field("rezero", rezero, "where the run's ROM (default_rom, --rom) lies beyond a joint's calibrated span, shift that joint's offset b just enough to read it, its gain m kept (the seed re-tuned its sensors to the ROM in use, 8.5.2); false: keep b, the reading saturates", {});
  }
};

struct RobotConfig {
  int schema_version = 1;
  std::string name;
  std::string description;
  BodyConfig body;
  std::map<std::string, LegTypeConfig> legs;  // leg types: front, middle, rear
  std::map<std::string, RomSet> rom;          // named ROM sets
  std::string default_rom;
  RobotMeshesConfig meshes;
  std::optional<PneumaticsConfig> pneumatics;  // muscles, valves, supply (engine/pneumatics)
  std::optional<RobotSensorsConfig> sensors;   // joint angle sensor calibration
  template <class A>
  void visit(A& a) {
    a.field("schema_version", schema_version, "robot file format version", {.min = "1", .max = "1"});
    a.field("name", name, "robot name", {.required = true});
    a.field("description", description, "free text");
    a.field("body", body, "body dimensions");
    a.field("legs", legs, "leg types front, middle and rear, each described for its right-side leg", {.required = true});
    a.field("rom", rom, "named range-of-motion sets: set -> leg -> joint -> [min, max], in the engine's angle convention", {.required = true});
    a.field("default_rom", default_rom, "ROM set used when a scenario names none", {.required = true});
    a.field("meshes", meshes, "meshes drawing each segment (renderer, URDF export); segments without one use generated meshes");
    a.field("pneumatics", pneumatics, "muscles, pressure lines, valves and air supply");
    a.field("sensors", sensors, "joint angle sensors: their calibration file (the seed's table 11 for Robot V)");
    a.ignore("params");
  }
};

}  // namespace blaberus::dsl
