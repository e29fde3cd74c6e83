#pragma once
// The seed's chapter 6 performance metrics of a walking run (joint angle and foot position
// errors, forward velocity, body bounce and rotation, falls, segment contacts, air, speed of the
// simulation), as pure functions of a recorded WalkingTrace (the figures: tasks/walking_figures.h).
//
// The window: samples with t >= settle, cut to the largest whole number of cycle_period that
// fits (the end is interpolated between samples); cycle_period 0 takes the whole window.
// Joint and foot errors use every sample of that window; the fall check uses the whole run.
// Errors are actual - desired. NaN samples are skipped and counted; a metric that cannot be
// computed (no data, fewer than one cycle, zero reference height) is null with a "reason".
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/walking_trace.h"

namespace blaberus::analysis {

// Fall thresholds: the body's COM below this fraction of the standing height, or |roll| or
// |pitch| above this angle.
inline constexpr double kFallHeightFraction = 0.6;
inline constexpr double kFallTiltDeg = 30.0;

// The metrics tree; its keys are listed in the README ("Walking metrics"). Never throws for
// odd data (empty, short, mismatched lengths, NaN): the affected part becomes null + "reason".
nlohmann::json walking_metrics(const WalkingTrace& trace);


}  // namespace blaberus::analysis
