#pragma once
// The figures of a walking run's animal comparison (seed figures 95-107): per joint, the
// desired and measured angle against time with the animal's walking range and the robot's
// reference ROM as horizontal lines (and a digitised animal history when given); and one figure
// of every compared joint's ranges side by side (table 13 drawn, with the robot's swept range).
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/animal_range.h"
#include "plot/figure.h"

namespace blaberus::tasks {

struct JointRangeSeries {
  std::string joint;                // "RF.cf"
  std::vector<double> t, q_des, q;  // the window's samples [s], [deg]
  std::vector<double> animal_t, animal_q;  // digitised history, empty if none [s], [deg]
};

// The legend's names: the animal set's range and the reference set's ("desired ROM").
struct RangeLabels {
  std::string animal = "animal range", reference = "desired ROM";
};

// One panel: the joint's histories and its two ranges; `convention` is named in the axis label.
plot::Figure joint_range_figure(const JointRangeSeries& s, const analysis::AnimalRangeRow& row, const std::string& convention,
                                const RangeLabels& labels = {});

// Every row as three bars (animal range, reference ROM, measured range), joints top to bottom.
plot::Figure range_overview_figure(const std::vector<analysis::AnimalRangeRow>& rows, const std::string& convention,
                                   const std::string& title, const RangeLabels& labels = {});

}  // namespace blaberus::tasks
