#pragma once
// How far a walking robot's joints fall short of an animal's walking range (the seed's 9.5 and
// table 13): per joint, the range the robot's angle swept over the analysed window against the
// animal's range, how far short it stays at each end and what share of the animal range it
// covers. Pure functions of angle histories and ranges, in whatever one unit the caller uses
// (the walking task passes degrees); the shortfalls do not depend on the angle convention,
// since every convention shifts a joint's angles and ranges by the same offset.
#include <string>
#include <vector>

namespace blaberus::analysis {

struct AngleRange {
  double min = 0, max = 0;  // min <= max; NaN: not known
};

// The lowest and highest finite sample of `q` whose time lies in [t0, t1]; `samples` counts
// them (0: no finite sample there, the range is NaN). t and q have equal lengths.
struct SweptRange {
  AngleRange range;
  int samples = 0;
};
SweptRange swept_range(const std::vector<double>& t, const std::vector<double>& q, double t0, double t1);

// The robot's swept range against the animal's. short_low: how far above the animal's minimum
// the robot's minimum stays (0 when it reaches it); short_high likewise below the maximum.
// coverage: the share of the animal range inside the robot's range, 0..1 (a zero-width animal
// range is covered 1 or 0). `short_of` is true when either end is short by more than `tolerance`.
struct RangeShortfall {
  double short_low = 0, short_high = 0;
  double coverage = 0;
  bool short_of = false;
};
RangeShortfall range_shortfall(const AngleRange& robot, const AngleRange& animal, double tolerance);

// One joint of the comparison table (animal_range.csv).
struct AnimalRangeRow {
  std::string joint;      // "RF.cf"
  AngleRange commanded;   // the desired (commanded) angle's swept range
  AngleRange measured;    // the measured angle's swept range
  AngleRange animal;      // the animal's walking range (table 13)
  AngleRange reference;   // the robot's reference ROM (table 13's desired ROM); NaN if the set has none
  int samples = 0;        // finite measured samples in the window
  RangeShortfall shortfall;  // measured against animal
};

// The input of one joint: its name, its desired and measured histories and the two ranges.
struct JointAngles {
  std::string joint;
  const std::vector<double>* q_des = nullptr;
  const std::vector<double>* q = nullptr;
  AngleRange animal, reference;
};

// One row per joint, in the given order. A joint without finite measured samples in the window
// has NaN ranges and is not counted short (its row says samples = 0).
std::vector<AnimalRangeRow> animal_range_table(const std::vector<double>& t, const std::vector<JointAngles>& joints, double t0,
                                               double t1, double tolerance);

// How many rows are short of the animal range.
int joints_short(const std::vector<AnimalRangeRow>& rows);

}  // namespace blaberus::analysis
