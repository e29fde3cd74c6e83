#pragma once
// Pneumatic actuation as the robot file and scenarios describe it (typed, SI). Pressures are
// absolute inside the engine; every key that holds a pressure says which it is in its name
// (`_gauge` or `_absolute`). The compile step (engine/pneumatics/pneumatic_model.h) turns the
// robot part into an immutable PneumaticModel.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dsl/archive.h"

namespace blaberus::dsl {

using AngularDamping = Q<Dim{2, 1, -1, -1}>;  // N*m*s/rad
using PerAngle = Q<Dim{0, 0, 0, -1}>;         // 1/rad: duty per radian of error
using TimePerAngle = Q<Dim{0, 0, 1, -1}>;     // s/rad: duty per rad/s
using PerTorque = Q<Dim{-2, -1, 2, 0}>;       // 1/(N*m): duty per N*m of torque error

enum class ForceModelKind { TonduLopez, Sarosi };
template <>
struct EnumNames<ForceModelKind> {
  static constexpr std::array names{std::pair{ForceModelKind::TonduLopez, "tondu_lopez"}, std::pair{ForceModelKind::Sarosi, "sarosi"}};
};

enum class FlowModelKind { Seed, Iso6358 };
template <>
struct EnumNames<FlowModelKind> {
  static constexpr std::array names{std::pair{FlowModelKind::Seed, "seed"}, std::pair{FlowModelKind::Iso6358, "iso6358"}};
};

enum class SupplyKind { Ideal, Finite };
template <>
struct EnumNames<SupplyKind> {
  static constexpr std::array names{std::pair{SupplyKind::Ideal, "ideal"}, std::pair{SupplyKind::Finite, "finite"}};
};

enum class ValveModelKind { Switching, Averaged };
template <>
struct EnumNames<ValveModelKind> {
  static constexpr std::array names{std::pair{ValveModelKind::Switching, "switching"}, std::pair{ValveModelKind::Averaged, "averaged"}};
};

enum class Flexion { Positive, Negative };
template <>
struct EnumNames<Flexion> {
  static constexpr std::array names{std::pair{Flexion::Positive, "positive"}, std::pair{Flexion::Negative, "negative"}};
};

enum class JointControlKind { P, PD, Torque, StanceForce };
template <>
struct EnumNames<JointControlKind> {
  static constexpr std::array names{std::pair{JointControlKind::P, "p"}, std::pair{JointControlKind::PD, "pd"},
                                    std::pair{JointControlKind::Torque, "torque"}, std::pair{JointControlKind::StanceForce, "stance_force"}};
};

// Sarosi's exponential form, F = (a p + b) exp(c h) + d p h + e p + f, p gauge, h contraction.
struct SarosiConfig {
  Area a, d, e;
  Force b, f;
  double c = 0.0;
  double min_contraction = 0.0;
  template <class A>
  void visit(A& a_) {
    a_.field("a", a, "coefficient of p in the exponential term (force per gauge pressure)", {.required = true, .min = "-1 m^2", .max = "1 m^2"});
    a_.field("b", b, "constant of the exponential term", {.required = true, .min = "-1e5 N", .max = "1e5 N"});
    a_.field("c", c, "exponent per unit contraction", {.required = true});
    a_.field("d", d, "coefficient of p*h", {.required = true, .min = "-1 m^2", .max = "1 m^2"});
    a_.field("e", e, "coefficient of p", {.required = true, .min = "-1 m^2", .max = "1 m^2"});
    a_.field("f", f, "constant force", {.required = true, .min = "-1e5 N", .max = "1e5 N"});
    a_.field("min_contraction", min_contraction,
             "below this contraction (the data's smallest) the form is held at its value there: the exponential grows without bound when stretched",
             {.min = "-0.2", .max = "0.5"});
  }
};

// The seed's stiff-then-collapse behaviour of a Festo tube pushed shorter than its free length.
struct BucklingConfig {
  bool enabled = false;
  Force stiffness{2.0e4};      // pushing force per unit of contraction beyond the free length
  Force collapse_force{40.0};  // the push at which the tube buckles
  double residual = 0.1;       // fraction of collapse_force left after buckling
  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "model compression (true) or a slack muscle with zero force (false)");
    a.field("stiffness", stiffness, "push per unit contraction beyond the free length, before buckling", {.min = "0 N", .max = "1e8 N"});
    a.field("collapse_force", collapse_force, "push at which the tube buckles", {.min = "0 N", .max = "1e5 N"});
    a.field("residual", residual, "fraction of collapse_force that remains once buckled", {.min = "0", .max = "1"});
  }
};

struct MuscleTypeConfig {
  Length r0;                       // eq. 40 radius at rest
  Angle alpha0;                    // braid angle at rest: the default a, b only
  std::optional<double> a, b;      // eq. 40 coefficients; default 3/tan^2(alpha0), 1/sin^2(alpha0)
  std::optional<SarosiConfig> sarosi;
  double max_contraction = 0.20;   // the seed: 20 %; Festo's data sheet: 25 %
  double max_stretch = 0.03;       // the seed: 3 %; Festo: up to about 5 %
  Force stretch_stiffness{2.0e5};  // end stop beyond max_stretch, per unit strain
  BucklingConfig buckling;
  Volume fitting_volume{2.0e-6};   // dead volume of the end fittings
  std::string note;
  template <class A>
  void visit(A& a_) {
    a_.field("r0", r0, "radius at rest (eq. 40)", {.required = true, .min = "0 m", .max = "0.5 m"});
    a_.field("alpha0", alpha0, "braid angle at rest (eq. 39); gives the default a, b (the volume follows the force law)", {.required = true, .min = "1 deg", .max = "89 deg"});
    a_.field("a", a, "eq. 40 coefficient a (fitted); default 3/tan^2(alpha0)", {.min = "0"});
    a_.field("b", b, "eq. 40 coefficient b (fitted); default 1/sin^2(alpha0)", {.min = "0"});
    a_.field("sarosi", sarosi, "coefficients of the fitted exponential force model");
    a_.field("max_contraction", max_contraction, "largest contraction (seed 20 %, Festo 25 %)", {.min = "0", .max = "0.5"});
    a_.field("max_stretch", max_stretch, "largest stretch beyond the rest length (seed 3 %, Festo 5 %)", {.min = "0", .max = "0.2"});
    a_.field("stretch_stiffness", stretch_stiffness, "end-stop force per unit strain beyond max_stretch", {.min = "0 N", .max = "1e9 N"});
    a_.field("buckling", buckling, "behaviour when pushed shorter than the free length");
    a_.field("fitting_volume", fitting_volume, "dead volume of the end fittings", {.min = "0 m^3", .max = "1 L"});
    a_.field("note", note, "where the numbers come from");
  }
};

// A further joint a muscle crosses (a muscle across two joints).
struct MuscleSpanConfig {
  std::string joint;  // joint of the same leg ("ft")
  Length moment_arm;
  Angle reference_angle;
  Flexion shortens_with = Flexion::Positive;
  template <class A>
  void visit(A& a) {
    a.field("joint", joint, "joint of the same leg the muscle also crosses", {.required = true});
    a.field("moment_arm", moment_arm, "moment arm r at that joint (eq. 44)", {.required = true, .min = "0 m", .max = "0.5 m"});
    a.field("reference_angle", reference_angle, "angle of that joint where the lever is perpendicular to the muscle", {.required = true, .min = "-360 deg", .max = "360 deg"});
    a.field("shortens_with", shortens_with, "the muscle shortens as that joint's angle grows (positive) or falls (negative)");
  }
};

struct MuscleConfig {
  std::string type;
  Length nominal_length;
  double contraction_at_reference = 0.10;
  std::optional<Length> moment_arm;  // this muscle's own arm at its joint; default: its line's
  std::vector<MuscleSpanConfig> also_spans;
  template <class A>
  void visit(A& a) {
    a.field("type", type, "a key of pneumatics.muscle_types", {.required = true});
    a.field("moment_arm", moment_arm, "this muscle's moment arm at the line's joint; default: the line's, else the joint's", {.min = "0 m", .max = "0.5 m"});
    a.field("nominal_length", nominal_length, "rest length l0 (unloaded, unpressurised)", {.required = true, .min = "1 mm", .max = "5 m"});
    a.field("contraction_at_reference", contraction_at_reference, "contraction when the joints are at their reference angles", {.min = "-0.2", .max = "0.5"});
    a.field("also_spans", also_spans, "further joints this muscle crosses (a two-joint muscle)");
  }
};

// One pressure line: one inlet and one outlet valve, one pressure sensor, one or more muscles.
struct PressureLineConfig {
  std::vector<MuscleConfig> muscles;
  Volume tube_volume{3.0e-6};
  std::optional<Length> moment_arm;  // flexor and extensor may differ (the seed's front beta, 10.3.3)
  template <class A>
  void visit(A& a) {
    a.field("muscles", muscles, "the muscles on this line (one pressure for all)", {.required = true});
    a.field("moment_arm", moment_arm, "moment arm of this line's muscles; default: the joint's moment_arm", {.min = "0 m", .max = "0.5 m"});
    a.field("tube_volume", tube_volume, "volume of the tube from the valves to the muscles", {.min = "0 m^3", .max = "1 L"});
  }
};

struct JointActuationConfig {
  Length moment_arm;
  Angle reference_angle;
  Flexion flexion = Flexion::Positive;
  double efficiency = 1.0;
  PressureLineConfig flexor, extensor;
  std::optional<Pressure> reflex_pressure_gauge;
  template <class A>
  void visit(A& a) {
    a.field("moment_arm", moment_arm, "moment arm r of eq. 44, both lines (shorthand; a line's or muscle's own moment_arm overrides it)", {.min = "0 m", .max = "0.5 m"});
    a.field("reference_angle", reference_angle, "joint angle (engine convention, right leg) where the lever is perpendicular to the muscles", {.required = true, .min = "-360 deg", .max = "360 deg"});
    a.field("flexion", flexion, "the flexor turns the joint towards positive or negative angles (right leg)");
    a.field("efficiency", efficiency, "fraction of the predicted torque that reaches the joint (seed: 100 %)", {.min = "0", .max = "1"});
    a.field("flexor", flexor, "the flexor pressure line", {.required = true});
    a.field("extensor", extensor, "the extensor pressure line", {.required = true});
    a.field("reflex_pressure_gauge", reflex_pressure_gauge, "tensioning-reflex minimum pressure (gauge); default: computed offline", {.min = "0 Pa", .max = "150 psi"});
  }
};

struct ValveConfig {
  FlowModelKind flow_model = FlowModelKind::Seed;
  Area area_flow_coefficient{1.8e-5 * 0.3048 * 0.3048};  // A_p C_q, Nelson's 1.8e-5 ft^2
  SonicConductance sonic_conductance{3.3e-9};  // about A_p C_q above at 20 C
  double critical_ratio = 0.3;
  Time open_delay{2e-3}, close_delay{5e-3};
  template <class A>
  void visit(A& a) {
    a.field("flow_model", flow_model, "mass flow law: seed (eqs. 41-43) | iso6358");
    a.field("area_flow_coefficient", area_flow_coefficient, "A_p*C_q of eq. 41 (seed: 1.8e-5 ft^2)", {.min = "0 m^2", .max = "1e-3 m^2"});
    a.field("sonic_conductance", sonic_conductance, "ISO 6358 sonic conductance C", {.min = "0 m^4*s/kg", .max = "1e-5 m^4*s/kg"});
    a.field("critical_ratio", critical_ratio, "ISO 6358 critical pressure ratio b", {.min = "0", .max = "0.99"});
    a.field("open_delay", open_delay, "time from command to open (seed: 2 ms)", {.min = "0 s", .max = "1 s"});
    a.field("close_delay", close_delay, "time from command to closed (seed: 5 ms)", {.min = "0 s", .max = "1 s"});
  }
};

struct SupplyConfig {
  SupplyKind kind = SupplyKind::Finite;
  Pressure regulator_pressure_gauge{90 * 6894.757293168361};
  SonicConductance regulator_conductance{3.0e-8};
  Volume line_volume{5.0e-5};
  template <class A>
  void visit(A& a) {
    a.field("kind", kind, "ideal (constant pressure) | finite (a regulator and a line of finite flow capacity)");
    a.field("regulator_pressure_gauge", regulator_pressure_gauge, "regulator set pressure, gauge (seed: 90 psi)", {.min = "0 Pa", .max = "150 psi"});
    a.field("regulator_conductance", regulator_conductance, "ISO 6358 sonic conductance of regulator and supply hose", {.min = "0 m^4*s/kg", .max = "1e-5 m^4*s/kg"});
    a.field("line_volume", line_volume, "volume of the manifold the inlet valves draw from", {.min = "1e-9 m^3", .max = "100 L"});
  }
};

struct PneumaticsConfig {
  std::map<std::string, MuscleTypeConfig> muscle_types;
  std::map<std::string, std::map<std::string, JointActuationConfig>> joints;  // leg type -> joint -> actuation
  ValveConfig valves;
  SupplyConfig supply;
  Time pwm_period{0.02};
  double polytropic_exponent = 1.2;
  Temperature temperature{293.15};
  Pressure atmosphere_absolute{101325.0};
  Force reflex_tension{10.0};
  double moment_arm_scale = 1.0;  // every moment arm times this: the sensitivity to the assumed arms
  template <class A>
  void visit(A& a) {
    a.field("muscle_types", muscle_types, "muscle types by name", {.required = true});
    a.field("joints", joints, "actuation per leg type and joint (right-side leg; left legs mirror)", {.required = true});
    a.field("valves", valves, "inlet and outlet valves (Matrix 850 / 750)");
    a.field("supply", supply, "the shared air supply");
    a.field("pwm_period", pwm_period, "PWM period of every valve", {.min = "0.1 ms", .max = "1 s"});
    a.field("polytropic_exponent", polytropic_exponent, "chamber polytropic exponent n (1 isothermal .. 1.4 adiabatic)", {.min = "1", .max = "1.4"});
    a.field("temperature", temperature, "supply air temperature", {.min = "200 K", .max = "400 K"});
    a.field("atmosphere_absolute", atmosphere_absolute, "ambient pressure, absolute", {.min = "50 kPa", .max = "120 kPa"});
    a.field("reflex_tension", reflex_tension, "tension the offline tensioning-reflex pressure keeps in every muscle over the ROM", {.min = "0 N", .max = "1000 N"});
    a.field("moment_arm_scale", moment_arm_scale, "every moment arm (joints, lines, muscles, also_spans) times this factor; the seed gives no arms, so studies try 0.75 and 1.25", {.min = "0.1", .max = "10"});
  }
};

// ---- scenario side: how a run uses the pneumatics -----------------------------------------

struct JointGains {
  PerAngle kp{4.0};
  TimePerAngle kd{0.0};
  PerTorque k_torque{0.5};
  template <class A>
  void visit(A& a) {
    a.field("kp", kp, "duty per radian of angle error (P and PD), e.g. 4 rad^-1", {.min = "0 rad^-1", .max = "1000 rad^-1"});
    a.field("kd", kd, "duty per rad/s of angular velocity (PD)", {.min = "0 s/rad", .max = "1000 s/rad"});
    a.field("k_torque", k_torque, "duty per N*m of torque error (torque control), e.g. 0.5 N^-1*m^-1", {.min = "0 N^-1*m^-1", .max = "1000 N^-1*m^-1"});
  }
};

// A second gain set for walking with ground contact (the seed tuned air and ground gains apart).
struct GroundGainsConfig {
  JointGains gains;
  std::map<std::string, JointGains> joint_gains;
  template <class A>
  void visit(A& a) {
    a.field("gains", gains, "gains of every joint");
    a.field("joint_gains", joint_gains, "per-joint gains, by joint name (RF.cf)");
  }
};

struct JointControlConfig {
  JointControlKind kind = JointControlKind::P;
  JointGains gains;
  std::map<std::string, JointGains> joint_gains;  // "RF.cf" -> gains
  std::optional<GroundGainsConfig> ground;        // walking with ground contact; default: the gains above
  double deadband = 0.02;                         // |duty| below this opens no valve
  double reflex_gain = 5.0;                       // inlet duty per unit of relative pressure deficit
  Frequency velocity_filter{25};                  // cutoff of the rate estimator (control/velocity_estimator.h)
  template <class A>
  void visit(A& a) {
    a.field("kind", kind, "p (the seed) | pd | torque | stance_force (pressure loops, force and stiffness control in stance, settings in stance_control)");
    a.field("gains", gains, "gains of every joint");
    a.field("joint_gains", joint_gains, "per-joint gains, by joint name (RF.cf)");
    a.field("ground", ground, "walking task: the gain set used with ground contact (supported, ground, standing); air walking uses the gains above");
    a.field("deadband", deadband, "duty demands below this open no valve", {.min = "0", .max = "0.5"});
    a.field("reflex_gain", reflex_gain, "tensioning reflex: inlet duty per relative pressure deficit", {.min = "0"});
    a.field("velocity_filter", velocity_filter,
            "PD's joint rate is estimated from the angle readings (Robot V measures no velocity): a backward difference "
            "through a first-order low pass of this cutoff (lag about 1/(2 pi f))", {.min = "0.1 Hz", .max = "100 kHz"});
  }
};

struct PneumaticsRunConfig {
  ForceModelKind force_model = ForceModelKind::TonduLopez;
  ValveModelKind valve_model = ValveModelKind::Averaged;
  Time substep{5e-4};
  bool tensioning_reflex = false;
  template <class A>
  void visit(A& a) {
    a.field("force_model", force_model, "muscle force: tondu_lopez (eq. 40) | sarosi (fitted)");
    a.field("valve_model", valve_model, "switching (valves open and close inside each period) | averaged (flow times effective duty)");
    a.field("substep", substep, "integration step of the pneumatics (switching needs about 0.1 ms)", {.min = "1 us", .max = "10 ms"});
    a.field("tensioning_reflex", tensioning_reflex, "keep the offline minimum pressure in every muscle");
  }
};

struct ActuatorRigConfig {
  std::string muscle_type = "dmsp20";
  Length nominal_length{0.3};
  Mass load{10 * 0.45359237};
  std::vector<Pressure> supply_pressures_gauge{{206842.7}, {344737.9}, {482633.0}, {620528.2}};
  Damping damping{400.0};
  Time duration{1.0};
  Time sample{1e-3};
  template <class A>
  void visit(A& a) {
    a.field("muscle_type", muscle_type, "muscle type of the robot file under test");
    a.field("nominal_length", nominal_length, "rest length of the muscle on the rig", {.min = "1 mm", .max = "5 m"});
    a.field("load", load, "hanging mass (seed: 10 lb)", {.min = "0 kg", .max = "1000 kg"});
    a.field("supply_pressures_gauge", supply_pressures_gauge, "regulator pressures to run, gauge", {.min = "0 Pa", .max = "1 MPa"});
    a.field("damping", damping, "viscous damping of the muscle and rig", {.min = "0 kg/s", .max = "1e6 kg/s"});
    a.field("duration", duration, "time after the inlet opens", {.min = "1 ms", .max = "60 s"});
    a.field("sample", sample, "signal sample interval", {.min = "10 us", .max = "1 s"});
  }
};

struct ForceMapTaskConfig {
  std::string data = "data/festo_dmsp20_force_map.csv";
  std::string muscle_type = "dmsp20";
  Length nominal_length{0.3};
  template <class A>
  void visit(A& a) {
    a.field("data", data, "force map CSV (pressure_kPa gauge, length_mm, force_N), relative to the scenario file");
    a.field("nominal_length", nominal_length, "rest length of the measured muscle (DMSP-20-300: 300 mm)", {.min = "1 mm", .max = "5 m"});
    a.field("muscle_type", muscle_type, "muscle type of the robot file whose parameters are drawn");
  }
};

struct JointStepConfig {
  std::string joint = "RF.cf";
  Angle from{0.0}, to{0.35};
  Time step_time{0.2}, duration{1.5};
  InertiaQ inertia{2.0e-3};
  AngularDamping damping{0.05};
  Torque load{0.0};
  Frequency control_rate{100.0};
  template <class A>
  void visit(A& a) {
    a.field("joint", joint, "joint to step (RF.cf)");
    a.field("from", from, "desired angle before the step (engine convention)", {.min = "-360 deg", .max = "360 deg"});
    a.field("to", to, "desired angle after the step", {.min = "-360 deg", .max = "360 deg"});
    a.field("step_time", step_time, "when the step happens", {.min = "0 s", .max = "100000 s"});
    a.field("duration", duration, "length of each run", {.min = "10 ms", .max = "60 s"});
    a.field("inertia", inertia, "inertia about the joint axis of everything distal", {.min = "1e-9 kg*m^2", .max = "100 kg*m^2"});
    a.field("damping", damping, "viscous joint damping", {.min = "0 kg*m^2/s/rad", .max = "1000 kg*m^2/s/rad"});
    a.field("load", load, "constant external torque on the joint", {.min = "-1000 N*m", .max = "1000 N*m"});
    a.field("control_rate", control_rate, "rate of the joint controller", {.min = "1 Hz", .max = "10 kHz"});
  }
};

// The pressure_step task: one line's pressure loop (control/pressure_loop.h, its settings from
// stance_control.pressure_loop) on a blocked chamber, steps up and down against the full valve,
// and sinusoidal demands for its tracking bandwidth. Pressures gauge.
struct PressureStepConfig {
  std::string line = "RF.cf.flexor";
  Pressure from{150e3}, to{250e3};
  Time step_time{0.1}, duration{0.6};
  Frequency control_rate{1000.0};
  std::vector<Frequency> frequencies{{1.0}, {2.0}, {5.0}, {10.0}, {20.0}};
  Pressure amplitude{25e3};
  int periods = 2;
  template <class A>
  void visit(A& a) {
    a.field("line", line, "pressure line to step (leg.joint.flexor | leg.joint.extensor, e.g. RF.cf.flexor)");
    a.field("from", from, "line pressure before the step up (and after the step down), gauge", {.min = "0 kPa", .max = "2000 kPa"});
    a.field("to", to, "line pressure after the step up (and before the step down), gauge", {.min = "0 kPa", .max = "2000 kPa"});
    a.field("step_time", step_time, "when each step happens", {.min = "0 s", .max = "100000 s"});
    a.field("duration", duration, "length of each step run", {.min = "10 ms", .max = "60 s"});
    a.field("control_rate", control_rate, "rate of the pressure loop (a whole number of pneumatics.substep)", {.min = "1 Hz", .max = "10 kHz"});
    a.field("frequencies", frequencies, "sinusoidal demands around the middle of from and to, one run each, for the tracking bandwidth",
            {.min = "0.01 Hz", .max = "1 kHz"});
    a.field("amplitude", amplitude, "amplitude of the sinusoidal demands", {.min = "0.1 kPa", .max = "1000 kPa"});
    a.field("periods", periods, "whole periods fitted at each frequency, after one settling period", {.min = "1", .max = "100"});
  }
};

}  // namespace blaberus::dsl
