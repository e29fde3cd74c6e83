#pragma once
// Clearance of a walking run (the seed's 9.6 question: the CF joint drags because the inclined
// coxa lowers it in forward swing): the height above the ground of three points of every leg
// at every logged sample, from the recorded joint angles and body pose. walking_metrics.h
// summarises them per leg, in swing and in stance.
#include <array>
#include <functional>
#include <vector>

#include "analysis/walking_trace.h"
#include "model/model.h"

namespace blaberus::analysis {

// The points, proximal to distal: the end of coxa I (the alpha joint on front and middle legs,
// the fixed bend on the rear), the CF joint and the FT joint (kinematics::LegPose's names).
inline constexpr std::array<const char*, 3> kClearancePoints{"coxa_I_end", "cf", "ft"};

// [leg][sample][point] height above the ground [m]; `ground_height(x, y)` is the ground's world
// height under a point. Legs are the trace's, matched to the model by name.
std::vector<std::vector<std::array<double, 3>>> clearance_heights(const model::Model& model, const WalkingTrace& trace,
                                                                  const std::function<double(double, double)>& ground_height);

}  // namespace blaberus::analysis
