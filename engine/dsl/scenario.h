#pragma once
// The typed scenario: what a user's YAML file says, fully resolved, in SI units.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dsl/dynamics_config.h"
#include "dsl/gait_config.h"
#include "dsl/hardware_config.h"
#include "dsl/ik_config.h"
#include "dsl/pose_config.h"
#include "dsl/render_config.h"
#include "dsl/resolve.h"
#include "dsl/robot_config.h"
#include "dsl/stance_control_config.h"

namespace blaberus::dsl {

enum class TaskKind { Workspace, IkGrid, IkTrain, IkValidation, ActuatorTestRig, MuscleForceMap, JointStep, PressureStep, Gait, Walking, TensioningReflex, Pose };
template <>
struct EnumNames<TaskKind> {
  static constexpr std::array names{std::pair{TaskKind::Workspace, "workspace"}, std::pair{TaskKind::IkGrid, "ik_grid"},
                                    std::pair{TaskKind::IkTrain, "ik_train"}, std::pair{TaskKind::IkValidation, "ik_validation"},
                                    std::pair{TaskKind::ActuatorTestRig, "actuator_test_rig"},
                                    std::pair{TaskKind::MuscleForceMap, "muscle_force_map"}, std::pair{TaskKind::JointStep, "joint_step"},
                                    std::pair{TaskKind::PressureStep, "pressure_step"},
                                    std::pair{TaskKind::Gait, "gait"}, std::pair{TaskKind::Walking, "walking"},
                                    std::pair{TaskKind::TensioningReflex, "tensioning_reflex"}, std::pair{TaskKind::Pose, "pose"}};
};

enum class BackendKind { Kinematic, Bullet, Hardware };
template <>
struct EnumNames<BackendKind> {
  static constexpr std::array names{std::pair{BackendKind::Kinematic, "kinematic"}, std::pair{BackendKind::Bullet, "bullet"},
                                    std::pair{BackendKind::Hardware, "hardware"}};
};

enum class FigureFormat { Png, Svg, Pdf };
template <>
struct EnumNames<FigureFormat> {
  static constexpr std::array names{std::pair{FigureFormat::Png, "png"}, std::pair{FigureFormat::Svg, "svg"},
                                    std::pair{FigureFormat::Pdf, "pdf"}};
};

enum class SignalFormat { Csv, Hdf5 };
template <>
struct EnumNames<SignalFormat> {
  static constexpr std::array names{std::pair{SignalFormat::Csv, "csv"}, std::pair{SignalFormat::Hdf5, "hdf5"}};
};

// A horizontal slice of a workspace cloud whose x extent is reported (the seed's "stance length
// at z = -8 in").
struct StanceSliceConfig {
  Length z;
  std::optional<Length> y;
  Length tolerance = inches(0.25);
  template <class A>
  void visit(A& a) {
    a.field("z", z, "height of the slice in the BC-joint frame", {.required = true, .min = "-1 m", .max = "1 m"});
    a.field("y", y, "also restrict to this lateral position (a foot-path plane)", {.min = "-1 m", .max = "1 m"});
    a.field("tolerance", tolerance, "half-thickness of the slice", {.min = "0 m", .max = "1 m"});
  }
};

struct WorkspaceTaskConfig {
  std::vector<std::string> legs{"RF", "RM", "RR"};
  std::string rom;  // empty: the robot's default_rom
  int samples_per_joint = 13;
  std::map<std::string, int> samples;  // per-joint override of samples_per_joint
  Length grid_cell = inches(0.25);
  std::vector<StanceSliceConfig> stance_slices;
  template <class A>
  void visit(A& a) {
    a.field("legs", legs, "legs to sweep (RF, RM, RR, LF, LM, LR)");
    a.field("rom", rom, "named ROM set of the robot file; default: the robot's default_rom");
    a.field("samples_per_joint", samples_per_joint, "grid points per joint over its range, ends included", {.min = "2", .max = "1000"});
    a.field("samples", samples, "per-joint override of samples_per_joint, e.g. {ft: 25}", {.min = "2", .max = "1000"});
    a.field("grid_cell", grid_cell, "cell size of the reachable-point grid", {.min = "0.1 mm", .max = "10 in"});
    a.field("stance_slices", stance_slices, "horizontal slices whose x extent is reported per leg");
  }
};

// A walking run's joint angles against an animal's walking range (seed 9.5, table 13): per joint
// the range the run swept, how far short of the animal's it stays, and a figure per joint.
struct AnimalComparisonConfig {
  std::string rom = "animal";              // ROM set of the robot file: the animal's range
  std::string reference_rom = "desired";   // ROM set drawn beside it: the robot's reference range
  std::string convention = "engine";       // the figures' and the table's angles (model/angle_convention.h)
  std::vector<std::string> legs{"RF", "RM", "RR"};
  Angle tolerance = degrees(1);            // a joint is short when an end misses by more than this
  std::string animal_csv;                  // digitised animal histories (analysis/animal_history_csv.h); empty: none
  template <class A>
  void visit(A& a) {
    a.field("rom", rom, "ROM set of the robot file holding the animal's walking range (Robot V: animal, table 13)");
    a.field("reference_rom", reference_rom, "ROM set drawn beside it as the robot's reference (Robot V: desired, table 13's desired ROM)");
    a.field("convention", convention, "angle convention of the figures and animal_range.csv: engine (Robot V's, table 13's) | cockroach (equation 46) | appendix | yobotics");
    a.field("legs", legs, "legs compared (the seed's figures 95-107: RF, RM, RR)");
    a.field("tolerance", tolerance, "a joint counts as short of the animal range when either end misses it by more than this", {.min = "0 deg", .max = "90 deg"});
    a.field("animal_csv", animal_csv, "digitised animal joint angles drawn against the robot's: CSV of t_s, then <LEG>.<joint> columns in degrees, cockroach convention; relative to the file that names it");
  }
};

struct OutputConfig {
  std::vector<FigureFormat> figure_formats{FigureFormat::Png, FigureFormat::Svg};
  SignalFormat signals = SignalFormat::Csv;
  std::vector<std::string> joint_angle_conventions;  // checked by the walking task (model/angle_convention.h)
  std::optional<AnimalComparisonConfig> animal_comparison;
  bool html_report = true;                 // report.html beside report.md (html/run_report_html.h)
  std::vector<std::string> replay_signals;  // empty: the task's choice
  Frequency replay_rate{50};
  template <class A>
  void visit(A& a) {
    a.field("figure_formats", figure_formats, "figure files to write: png | svg | pdf");
    a.field("signals", signals, "signal log format: csv | hdf5");
    a.field("joint_angle_conventions", joint_angle_conventions,
            "walking runs also write joint_angles_<convention>.csv (every joint's angle and target in degrees) in each: engine | appendix | yobotics | cockroach");
    a.field("animal_comparison", animal_comparison,
            "walking runs compare their joint angles with an animal's walking range (seed 9.5): animal_range.csv, figures/animal_range_*.png and report rows");
    a.field("html_report", html_report,
            "also write report.html: report.md's content and, for a run that records joint angles, a 3-D replay with plots (opens from disk, no network)");
    a.field("replay_signals", replay_signals,
            "signals plotted under the replay, their cursor at the replay's time (at most 4; names as `blaberus signals RUN` lists them); empty: the body height (the figure leg's beta angle when the body is held) and the figure leg's femur-tibia angle");
    a.field("replay_rate", replay_rate, "keyframes per second of the replay's animation (at most the log rate is used)", {.min = "1 Hz", .max = "1000 Hz"});
  }
};

// The tensioning_reflex task: air walking without and with the reflex (seed 8.5.3).
struct TensioningReflexConfig {
  std::string leg = "RF";
  std::vector<double> collapse_scales{0.5, 1.0, 2.0};
  int members = 1;
  template <class A>
  void visit(A& a) {
    a.field("leg", leg, "the leg whose joint and foot errors are compared (the seed's figures 83-86: RF)");
    a.field("collapse_scales", collapse_scales, "run the comparison at the buckling model's collapse force times each of these", {.min = "0.01", .max = "100"});
    a.field("members", members,
            "runs per case, member k with the joint damping times 1 + k 1e-4 (k 1e-5 N m s/rad where it is 0; physically nothing): air "
            "walking is chaotic, so the cases are compared by their ensemble means",
            {.min = "1", .max = "64"});
  }
};

struct Scenario {
  int schema_version = 1;
  std::string name;
  std::string description;
  TaskKind task = TaskKind::Workspace;
  BackendKind backend = BackendKind::Kinematic;
  std::uint64_t seed = 1;
  RobotConfig robot;
  WorkspaceTaskConfig workspace;
  IkConfig ik;
  IkGridTaskConfig ik_grid;
  IkTrainTaskConfig ik_train;
  IkValidationTaskConfig ik_validation;
  PneumaticsRunConfig pneumatics;
  JointControlConfig joint_control;
  StanceControlConfig stance_control;
  ActuatorRigConfig actuator_test_rig;
  ForceMapTaskConfig muscle_force_map;
  JointStepConfig joint_step;
  PressureStepConfig pressure_step;
  GaitConfig gait;
  DynamicsConfig dynamics;
  WalkingConfig walking;
  TensioningReflexConfig tensioning_reflex;
  PoseConfig pose;  // task pose
  HardwareConfig hardware;  // backend hardware
  OutputConfig output;
  std::optional<RenderConfig> render;
  template <class A>
  void visit(A& a) {
    a.field("schema_version", schema_version, "scenario language version this file is written for", {.required = true, .min = "1", .max = "1"});
    a.field("name", name, "scenario name (run folders are named after it); default: the file name");
    a.field("description", description, "what the scenario is for");
    a.field("task", task, "what the scenario does: workspace | ik_grid | ik_train | ik_validation | actuator_test_rig | muscle_force_map | joint_step | pressure_step | gait | walking | tensioning_reflex | pose", {.required = true});
    a.field("backend", backend, "where it runs: kinematic | bullet | hardware");
    a.field("seed", seed, "random seed; the same seed gives the same numbers");
    a.field("robot", robot, "the robot: a robot file (robots/robot5.yaml) or its contents", {.required = true});
    a.field("workspace", workspace, "settings of the workspace task");
    a.field("ik", ik, "inverse kinematics: method (nn | mmp), network weights, MMP settings");
    a.field("ik_grid", ik_grid, "settings of the ik_grid task (reachable-point grids)");
    a.field("ik_train", ik_train, "settings of the ik_train task (network training)");
    a.field("ik_validation", ik_validation, "settings of the ik_validation task (the seed's section 3.5)");
    a.field("pneumatics", pneumatics, "how the run simulates the pneumatics (force and valve models, step, reflex)");
    a.field("joint_control", joint_control, "joint controllers: position or torque demand to four valve duties");
    a.field("stance_control", stance_control, "joint_control.kind stance_force: swing and stance gains, posture, force distribution, the switch, the pressure loops");
    a.field("actuator_test_rig", actuator_test_rig, "settings of the actuator_test_rig task (seed figures 43, 46)");
    a.field("muscle_force_map", muscle_force_map, "settings of the muscle_force_map task (seed figure 42)");
    a.field("joint_step", joint_step, "settings of the joint_step task");
    a.field("pressure_step", pressure_step, "settings of the pressure_step task (a line's pressure loop: steps against the full valve, tracking bandwidth)");
    a.field("gait", gait, "settings of the gait task (foot paths, tripod, Cruse network, kinematic plant)");
    a.field("dynamics", dynamics, "the Bullet plant: physics step, contacts, feet, terrain, ground model, sensors, divergence guard");
    a.field("walking", walking, "settings of the walking task (mode air | supported | ground | standing, duration, initial state)");
    a.field("tensioning_reflex", tensioning_reflex, "settings of the tensioning_reflex task (air walking without and with the reflex)");
    a.field("hardware", hardware, "backend hardware: the I/O board's channel map and calibration, the transport (udp | serial | comedi), the real-time loop, the safety layer, the board emulator");
    a.field("pose", pose, "task pose: the joint angles to evaluate and draw, as a pose file writes them (legs: leg or leg type -> joint -> angle)");
    a.field("output", output, "what the run writes");
    a.field("render", render, "snapshots of the run under snapshots/ (OSMesa): {at: [0.6 s], views: [side, iso]} or {every: 50 ms}");
    a.ignore("params");
  }
};

struct LoadedScenario {
  Scenario scenario;
  Node tree;           // the resolved document tree (after extends, robot, --set and params)
  SourceMap sources;   // key path -> where its value was written
  std::filesystem::path file;
};

// Loads, resolves and types a scenario; every problem of the file in one InputError.
LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

// Where `key` (or the nearest enclosing key written in a file) was written, for error messages;
// the scenario file if none was.
SourceLoc source_of(const LoadedScenario& loaded, const std::string& key);

// A path written at `key`, taken relative to the file that wrote it (an absolute path as it is).
std::filesystem::path path_from_key(const LoadedScenario& loaded, const std::string& key, const std::string& value);

// Types an already resolved tree (used for robot files given directly, e.g. `blaberus fk --robot`).
RobotConfig load_robot(const std::filesystem::path& file, const std::vector<Override>& overrides = {},
                       SourceMap* sources = nullptr);

// Whether the run applies the sensor model: dynamics.sensors.enabled when written, else on for
// the walking task (Robot V's readings are 8-bit counts) and off for the others.
bool sensors_enabled(const Scenario& s);

nlohmann::json scenario_schema();
nlohmann::json robot_schema();
nlohmann::json resolved_json(const Scenario& s);

}  // namespace blaberus::dsl
