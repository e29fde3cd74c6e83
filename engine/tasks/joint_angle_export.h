#pragma once
// A walking run's joint angles in another convention (the seed's equation 46 for the cockroach,
// the appendix's, Yobotics'): joint_angles_<convention>.csv beside signals.csv, so a run can be
// laid over digitised animal data or the seed's own tables without converting by hand.
#include <filesystem>
#include <optional>
#include <string>

#include "analysis/walking_trace.h"
#include "model/angle_convention.h"

namespace blaberus::tasks {

// The convention of that name (engine | appendix | yobotics | cockroach), or none.
std::optional<model::AngleConvention> convention_named(const std::string& name);

// t_s, then <joint>.q_deg and <joint>.q_des_deg for every joint, in `to` (left legs keep their
// mirrored signs, as the conversions do). Written atomically.
void write_joint_angles_csv(const std::filesystem::path& path, const model::Model& model, const analysis::WalkingTrace& trace,
                            model::AngleConvention to);

}  // namespace blaberus::tasks
