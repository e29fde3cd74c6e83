#pragma once
// The report's view of a walking run's metrics tree (walking_metrics()): the headline rows for
// metrics.json and report.md, each n/a with its reason, the seed's numbers only beside the same
// kind of run, and the per-joint tracking errors as one table.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "record/report.h"

namespace blaberus::analysis {

// What was run, as walking_report_metrics reads it from metrics["run"].
struct WalkingRunKind {
  std::string mode;  // air | supported | ground | standing
  std::string gait;  // tripod | cruse
};
WalkingRunKind walking_run_kind(const nlohmann::json& metrics);

// Rows for metrics.json and the report table. Body motion (speed, bounce, rotation, falls) is
// left out of air walking, where the body is held and they are zero by construction. The seed's
// chapter 7 values stand beside ground walking of the same gait only (they are simulated ground
// walking). With per_joint false the 2 x 24 per-joint rows are left out (the report shows them
// as walking_joint_error_table instead).
std::vector<record::Metric> walking_report_metrics(const nlohmann::json& metrics, bool per_joint = true);

// Joints as rows, legs as columns, "mean / max" |error| in degrees; empty rows when the tree
// has no joints.
record::Table walking_joint_error_table(const nlohmann::json& metrics);

}  // namespace blaberus::analysis
