#pragma once
// Calibration from (reading, value) pairs, as the seed calibrates Robot V (8.5.2): per joint the
// angle sensor's line, reading = b + m * (angle in degrees), table 11's form, from the readings
// at measured angles (the joint's extremes and more); per pressure line p [psi gauge] = m *
// reading + b from the reading with the line vented (0 psi) and readings against a reference
// gauge. Readings are the A/D's 8-bit counts, as both files store them.
//
// A fit is poor when a pair lies further from the line than the stated bound (in the value's
// unit: degrees or psi); poor fits are reported and not written unless the caller accepts them.
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "model/joint_calibration.h"
#include "plant/calibration.h"
#include "seam/plant_layout.h"

namespace blaberus::hardware {

struct CalibrationPair {
  std::string channel;  // a joint (RF.gamma) or a pressure line (RF.gamma.flexor)
  double reading = 0;   // [8-bit counts]
  double value = 0;     // [deg] or [psi gauge]
  int line = 0;         // in a pairs file, for messages
};

struct LineFit {
  double slope = 0, intercept = 0;  // value = slope * reading + intercept
  double max_residual = 0;          // [value unit]: the pair furthest from the line
  int points = 0;
};

// Least squares of value on reading. RunError for fewer than two points or readings that do not
// differ (no line through them).
LineFit fit_line(const std::vector<double>& reading, const std::vector<double>& value);

// Pairs from a CSV file `channel,reading,value` ('#' comments); InputError naming file:line:col
// for a cell that is not a number, a channel `known` does not hold, or a row with the wrong count.
std::vector<CalibrationPair> load_calibration_pairs(const std::filesystem::path& file, const std::vector<std::string>& known);
// Writes readings and values to 4 decimals; to4() is that rounding, applied to every pair a
// session records, so a refit of its pairs file gives the very same calibration.
std::string calibration_pairs_csv(const std::vector<CalibrationPair>& pairs, const std::string& what);
inline double to4(double v) { return std::round(v * 1e4) / 1e4; }

struct ChannelFit {
  std::string channel;
  LineFit fit;
  bool poor = false;
  std::string problem;  // why the channel has no fit ("1 point"), or why it is poor
};

// Fits every channel of `pairs` (in first-seen order): angles as reading = b + m * deg (the fit
// is done as deg on reading and inverted: the operator's angle carries the error of a protractor,
// the reading the A/D's), pressures as psi = m * reading + b. `bound`: the largest residual
// accepted [deg or psi].
std::vector<ChannelFit> fit_channels(const std::vector<CalibrationPair>& pairs, double bound);

// Table 11's file with the fitted joints' rows replaced (convention engine: the operator measures
// angles as the engine reports them) and every other row as it was; `previous` may be empty, then
// every joint of `layout` needs a fit.
std::string joint_calibration_csv(const std::vector<ChannelFit>& fits, const model::JointCalibrationTable* previous, const seam::PlantLayout& layout,
                                  const std::string& provenance);
// The pressure calibration file with the fitted lines replaced, the others as `previous` has them.
std::string pressure_calibration_csv(const std::vector<ChannelFit>& fits, const PressureCalibration& previous, const seam::PlantLayout& layout,
                                     const std::string& provenance);

// The fitted reading = b + m * deg of an angle fit.
inline double angle_b(const LineFit& f) { return -f.intercept / f.slope; }
inline double angle_m(const LineFit& f) { return 1.0 / f.slope; }

}  // namespace blaberus::hardware
