#pragma once
// A robot's joint angle sensor calibration: per joint the affine map from angle to A/D count,
//   count = b + m * (angle in degrees, in the convention the row names)
// as the seed's table 11 gives it for Robot V (hardware/robot5_joint_calibration.csv, named by the
// robot file's `sensors.calibration`). The simulated sensor model quantises through it; the
// hardware backend reads the same file to turn counts back into angles.
//
// File format (CSV, '#' starts a comment line, one header line):
//   index,label,joint,b,m,convention,note
// index: the robot's own sensor number (any integer, unique); label: free text; joint: the engine
// joint (leg.joint, e.g. RF.gamma); b [counts], m [counts per degree, not 0]; convention: engine |
// appendix | yobotics | cockroach (model/angle_convention.h); note: free text. A field holding a
// comma is written in double quotes.
#include <filesystem>
#include <string>
#include <vector>

#include "dsl/robot_config.h"
#include "model/angle_convention.h"
#include "model/model.h"

namespace blaberus::model {

struct CalibrationRow {
  int index = 0;
  std::string label;
  std::string joint;  // "RF.gamma"
  double b = 0, m = 0;
  AngleConvention convention = AngleConvention::Engine;
  std::string note;
  int line = 0;  // in the file, for messages
};

struct JointCalibrationTable {
  std::filesystem::path file;
  std::vector<CalibrationRow> rows;  // file order
};

// Parses the file. InputError naming file:line and the field for a missing or extra column, a
// number that is not one, m = 0, an unknown convention, a repeated index or joint, no rows.
JointCalibrationTable load_joint_calibration(const std::filesystem::path& file);

// One joint's map from its engine angle [rad] to counts: count = offset + gain * q.
struct AdcMap {
  double offset = 0;  // [counts]
  double gain = 0;    // [counts per rad]
  double count(double q) const { return offset + gain * q; }
  double angle(double count) const { return (count - offset) / gain; }  // the inverse [rad]
};

// Per model joint (joint index order). InputError naming the file:line of a row whose joint the
// model lacks, or the file when a model joint has no row.
std::vector<AdcMap> adc_maps(const JointCalibrationTable& table, const Model& model);

// Checks that every joint's range in ROM set `rom_set` of `robot` maps inside 0..full_count,
// allowing `tolerance` [rad] beyond the span at either end (the reading saturates there).
// InputError naming the row's file:line, the joint, its ROM and where it reads, for each joint
// beyond; `rom_key` names the key of the ROM set for a set the robot lacks.
void check_rom_fits(const JointCalibrationTable& table, const Model& model, const dsl::RobotConfig& robot, const std::string& rom_set,
                    double tolerance, double full_count = 255, const std::string& rom_key = "robot.sensors.check_rom");

// Where each end of a ROM reads: {count at min, count at max} of one joint.
std::pair<double, double> rom_counts(const AdcMap& map, double rom_min, double rom_max);

}  // namespace blaberus::model
