#pragma once
// A leg's foot path (seed chapter 4): stance is a straight line at z = ground in the plane
// y = const from the AEP back towards the PEP; swing is the parabola of equation 31 from
// wherever stance ended back to the AEP, optionally bulging outward in y (the seed's own
// suggestion, section 9.6, to keep the CF joint off the ground). SI units, the leg's BC frame.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "dsl/gait_config.h"
#include "model/model.h"

namespace blaberus::gait {

struct FootPath {
  double aep = 0, pep = 0;    // x [m]
  double ground = 0, zmax = 0;
  double y = 0;               // the path plane in the leg's own frame (left legs: mirrored)
  double bulge = 0;           // outward, >= 0
  double stroke() const { return aep - pep; }

  Eigen::Vector3d stance_point(double x) const { return {x, y, ground}; }
  // Swing from `start` (where stance ended) to the AEP: equation 31 with PEP := start.
  Eigen::Vector3d swing_point(double x, double start) const;
};

// The path of `leg` from the scenario (its type's entry; y mirrored for left legs).
FootPath foot_path(const dsl::GaitConfig& cfg, const model::LegModel& leg);
const dsl::FootPathConfig& path_config(const dsl::GaitConfig& cfg, const std::string& leg_type);

// Points of one nominal cycle, stance AEP -> PEP then swing PEP -> AEP, `per_phase` each.
std::vector<Eigen::Vector3d> cycle_points(const FootPath& path, int per_phase);
// Swing points from `start` to the AEP.
std::vector<Eigen::Vector3d> swing_points(const FootPath& path, double start, int n);

}  // namespace blaberus::gait
