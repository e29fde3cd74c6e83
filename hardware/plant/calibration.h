#pragma once
// Counts to engine values and back, for every input channel: what the hardware plant reads and
// what the board emulator writes (it applies the same maps in reverse).
//
// Angles: each joint's side a reads table 11's map, count = b + m * angle (model::AdcMap, through
// robot.sensors.calibration and its rezero, as the simulated sensor model uses it). Side b is the
// flexible sensor on the other side of the joint, which bends the other way: ASSUMPTION (the seed
// prints one row per joint) it reads the mirror image, count_b = full - count_a.
// Pressures: per line, p [psi gauge] = m * reading + b, reading in the A/D's 8-bit counts (the
// seed's rig line: m = 0.3712, b = -6.9159, figure 45), rescaled when the board reads more bits.
//
// Pressure calibration file (CSV, '#' comments, header `line,m,b`): line = joint.flexor or
// joint.extensor (RF.gamma.flexor), m [psi per count], b [psi]. Every line of the layout once.
#include <filesystem>
#include <vector>

#include "model/joint_calibration.h"
#include "seam/plant_layout.h"

namespace blaberus::hardware {

struct LineCalibration {
  double m = 0.3712, b = -6.9159;  // psi gauge = m * count8 + b
  int line = 0;                    // in the file
};

struct PressureCalibration {
  std::filesystem::path file;
  std::vector<LineCalibration> lines;  // 2 * joint + (0 flexor | 1 extensor)
};

// InputError naming file:line:col for a bad row (unknown line, m not a positive number, a line
// twice) or the file and the first line without a row.
PressureCalibration load_pressure_calibration(const std::filesystem::path& file, const seam::PlantLayout& layout);

class ChannelCalibration {
 public:
  // angle_a: per joint, counts of `bits` (0 .. 2^bits - 1) against the engine angle [rad].
  ChannelCalibration(std::vector<model::AdcMap> angle_a, PressureCalibration pressure, int bits, double atmosphere);

  double full() const { return full_; }  // the highest count
  int bits() const { return bits_; }
  double atmosphere() const { return atmosphere_; }  // [Pa]
  int joint_count() const { return static_cast<int>(angle_a_.size()); }

  double angle(int joint, int side, double count) const;        // [rad]
  double angle_count(int joint, int side, double angle) const;  // unclamped, unrounded
  double pressure(int line, double count) const;                // [Pa, absolute]
  double pressure_count(int line, double absolute) const;       // unclamped, unrounded
  double vented_count(int line) const { return pressure_count(line, atmosphere_); }
  double pressure_resolution(int line) const;                   // [Pa] per count
  const model::AdcMap& angle_map(int joint) const { return angle_a_.at(static_cast<std::size_t>(joint)); }
  const PressureCalibration& pressure_calibration() const { return pressure_; }

 private:
  std::vector<model::AdcMap> angle_a_;
  PressureCalibration pressure_;
  int bits_;
  double full_;
  double atmosphere_;
};

}  // namespace blaberus::hardware
