#pragma once
// Standing: does the simulated robot carry its weight where the inverse statics says it does?
// Side by side per foot, the vertical load the inverse statics assigns (sim/inverse_statics.h:
// six feet are statically indeterminate, so it takes the minimum-norm set of non-negative forces
// that balances the weight and both tipping moments) and the mean load the simulation's contacts
// carry after settling; then the totals and the centres of pressure (body frame).
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/walking_trace.h"
#include "record/report.h"

namespace blaberus::analysis {

// The inverse statics' answer for the standing pose, body frame.
struct StaticSupport {
  std::vector<double> foot_force;  // [N] per leg, trace leg order
  std::vector<Eigen::Vector3d> feet;  // [m] foot positions
};

// Agreement the README promises for standing: totals and centre of pressure within this share
// (the centre of pressure as a share of the body length).
inline constexpr double kStandingAgreement = 0.02;

// {"legs": [{leg, inverse_statics_N, inverse_statics_share, simulation_N, simulation_share}],
//  "total": {...}, "centre_of_pressure": {...}, "agree": bool, "reason"?}. `attachments`: each
// leg's BC joint in the body frame (trace leg order), to take the trace's BC-frame feet to the body.
nlohmann::json standing_balance(const WalkingTrace& tr, const std::vector<Eigen::Vector3d>& attachments, const StaticSupport& statics,
                                double body_length);

// The report's table of standing_balance(): one row per foot, then the total and the centre of pressure.
record::Table standing_balance_table(const nlohmann::json& balance);

}  // namespace blaberus::analysis
