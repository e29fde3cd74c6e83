#pragma once
// How often a run's muscles were pushed shorter than they would be free at their line pressure
// (slack: the tensioning reflex's minimum was not held) and how often hard enough to buckle
// (the tube's push, stiffness x excess contraction, beyond its collapse force). Measured after
// the run from its recorded true joint angles and line pressures, so it says whether a reflex
// comparison had any buckling to prevent.
#include <span>
#include <string>
#include <vector>

#include "pneumatics/pneumatic_model.h"

namespace blaberus::pneumatics {

struct LineSlack {
  std::string line;         // "RF.cf.flexor"
  double slack_share = 0;   // fraction of samples with some muscle of the line slack
  double buckled_share = 0; // fraction of samples with some muscle of the line buckled
  double min_gauge = 0;     // [Pa] lowest line pressure seen
};

// q[joint][sample] (true angles, model convention) and p_gauge[line][sample] on one time base;
// `lines` picks which lines to measure; samples before `first` are skipped. Muscle types without
// buckling count as slack only.
std::vector<LineSlack> line_slack(const PneumaticModel& pm, std::span<const std::vector<double>> q,
                                  std::span<const std::vector<double>> p_gauge, std::span<const int> lines, std::size_t first);

}  // namespace blaberus::pneumatics
