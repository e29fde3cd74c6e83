#pragma once
// The start pose of a walking run: walking.initial.pose with walking.initial.offsets added, the
// seed's gamma rotation test (9.5.3, figure 108: every joint held except gamma, turned inward
// or outward). The offset's sign is the same on every leg and both sides: positive moves the
// leg's foot away from the body's middle (x = 0) along the body's long axis, negative toward it.
// So `gamma: 0.2 rad` swings the front feet forward and the rear feet (and middle feet standing
// behind x = 0) backward, each leg by 0.2 rad about its gamma axis. (Away from the body origin
// in the plane was tried first: a rear foot near its farthest point on gamma's circle has no
// stable "away".)
#include <map>
#include <span>
#include <string>
#include <vector>

#include "model/model.h"

namespace blaberus::assemble {

// +1 when turning joint j of `leg` to larger angles (the leg's own signs) moves its foot away
// from x = 0 of the body at angles q, -1 when toward it, 0 when neither (the foot stands at
// x = 0, or the joint does not move it along x).
int outward_sign(const model::LegModel& leg, std::span<const double> leg_q, int joint);

struct OffsetProblem {
  std::string joint;    // the offsets' key
  std::string message;  // empty: none
};

// q (model order) with `offsets` (joint name -> [rad], positive outward) added on every leg that
// has the joint. A name no leg has, a leg where the sign is undefined, or an angle that leaves
// the leg's active ROM is returned as a problem (the first one), q unchanged.
std::vector<double> offset_pose(const model::Model& model, std::vector<double> q, const std::map<std::string, double>& offsets,
                                OffsetProblem* problem);

}  // namespace blaberus::assemble
