#pragma once
// The compiled, immutable pneumatic model of a robot: muscle types, one flexor and one extensor
// pressure line per joint (each with one inlet and one outlet valve and one or more muscles, a
// muscle possibly crossing two joints), the valves, the shared supply and the gas. Built once
// from the robot file's `pneumatics:` and the compiled kinematic Model; run state lives in
// PneumaticState (pneumatics/system.h).
//
// Orders: line index = 2 * joint + (0 flexor | 1 extensor), so valve index (seam/plant_layout.h)
// = 2 * line + (0 inlet | 1 outlet). Joint angles are the model's (engine convention, each leg in
// its own signs); the geometry is written for the right-side leg and mirrored with mirror_sign.
#include <string>
#include <vector>

#include "dsl/archive.h"
#include "model/model.h"
#include "pneumatics/flow.h"
#include "pneumatics/force_model.h"
#include "pneumatics/valve.h"

namespace blaberus::pneumatics {

// How a muscle's length depends on one joint: l = l_ref - shortening * r * sin(q_right - q0).
struct MuscleSpan {
  int joint = 0;          // robot joint index
  double moment_arm = 0;  // r [m]
  double reference = 0;   // q0 [rad], right-leg convention
  double shortening = 1;  // +1: shortens as the (right-leg) angle grows; -1: as it falls
  double mirror = 1;      // the joint's mirror_sign (engine angle -> right-leg angle)
  double efficiency = 1;  // of the joint the span drives
};

struct Muscle {
  int type = 0;              // into PneumaticModel::types
  double l0 = 0;             // rest length [m]
  double h_ref = 0;          // contraction at the reference angles
  std::vector<MuscleSpan> spans;
};

struct PressureLine {
  std::string name;          // "RF.cf.flexor"
  int joint = 0;
  std::vector<Muscle> muscles;
  double dead_volume = 0;    // tube + fittings [m^3]
  double reflex_pressure_gauge = 0;  // tensioning reflex minimum [Pa, gauge]: its largest value over the ROM
  // The reflex minimum against the line's joint angle, computed offline over the joint's ROM (the
  // other joints at mid range): what keeps every muscle of the line in tension there, so none is
  // pushed shorter than its free length and buckles (seed 8.5.3). Empty: reflex_pressure_gauge
  // everywhere (the robot file set it).
  std::vector<double> reflex_table;
  double reflex_q0 = 0, reflex_dq = 0;  // joint angle of the first sample, spacing [rad]
  double reflex_pressure_at(double q) const;  // [Pa, gauge], linear between samples, held beyond the ROM
};

struct JointActuation {
  std::string name;          // "RF.cf"
  double flexion = 1;        // +1: the flexor turns the joint to larger engine angles
  double rom_min = 0, rom_max = 0;
};

struct SupplyModel {
  dsl::SupplyKind kind = dsl::SupplyKind::Finite;
  double regulator_absolute = 0;  // [Pa, absolute]
  double conductance = 0;         // ISO C of regulator + hose
  double line_volume = 0;
};

struct PneumaticModel {
  std::vector<MuscleType> types;
  std::vector<VolumeCurve> volume_curves;  // one per type, for force_model (compile_pneumatics fills it)
  std::vector<JointActuation> joints;
  std::vector<PressureLine> lines;  // 2 per joint
  FlowLaw flow;
  ValveTiming timing;
  SupplyModel supply;
  double polytropic_exponent = 1.2;
  double temperature = 293.15;
  double atmosphere = 101325.0;  // [Pa, absolute]
  double reflex_tension = 10.0;
  dsl::ForceModelKind force_model = dsl::ForceModelKind::TonduLopez;
  std::vector<std::string> reach_warnings;  // joints whose pair cannot reach part of the ROM
  int joint_count() const { return static_cast<int>(joints.size()); }
  int line_count() const { return static_cast<int>(lines.size()); }
  int valve_count() const { return 2 * line_count(); }
  int muscle_count() const;
};

// Compiles the robot's pneumatics for `model` (its active ROM set) with the force model the run
// uses (the offline tensioning-reflex pressures and the reach check depend on it). InputError
// for unknown muscle types or joints, a joint without actuation, or a pressure line without
// muscles, each naming the key (and, with `sources`, file:line).
PneumaticModel compile_pneumatics(const dsl::PneumaticsConfig& cfg, const model::Model& model,
                                  dsl::ForceModelKind force_model, const dsl::SourceMap* sources = nullptr);

// Contraction of a muscle at joint angles q (model convention, the robot's joint vector).
double muscle_contraction(const Muscle& m, const double* q);

// Per joint, the predicted joint torque of one muscle's tension (eq. 44 with the efficiency;
// model convention): adds into tau.
void add_muscle_torque(const Muscle& m, double tension, const double* q, double* tau);

}  // namespace blaberus::pneumatics
