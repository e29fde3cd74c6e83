#pragma once
// The seed's chapter 7 figures of a walking run, from its trace.
#include <filesystem>
#include <string>

#include "analysis/walking_trace.h"
#include "plot/figure.h"

namespace blaberus::tasks {

// Writes into dir (created if missing), each in the given formats:
//   joint_angles_<leg>  desired vs actual angle of each joint of `leg`, one panel each (figs. 62/63/66/67)
//   foot_paths          desired vs actual foot x-z of the right legs, BC frame, equal aspect (figs. 64/68)
//   body_bounce         body COM height, then roll/pitch/yaw, against time (figs. 65/69)
//   footfall            commanded swing bars from `stance`, foot-off-ground bars from `foot_contact` if recorded
// A figure whose data the trace lacks is not written. Throws InputError for a leg the trace
// does not name, RunError when a file cannot be written.
void write_walking_figures(const analysis::WalkingTrace& trace, const std::filesystem::path& dir,
                           const plot::Formats& formats, const std::string& leg = "RF");

}  // namespace blaberus::tasks
