#pragma once
// A part of the robot other than a foot touching the ground, or leaving it. Ground truth that a
// simulated plant reports for the recorder and the metrics (never through Sensors: the real
// robot cannot feel its coxa scrape the floor); the seed's simulation could not see it (9.4.1).
#include <string>

namespace blaberus::seam {

struct ContactEvent {
  double t = 0;      // [s]
  int leg = -1;      // index into the layout's legs; -1 for the body
  std::string part;  // "coxa_I", "coxa_II", "femur", "tibia", "body"
  bool start = true; // false: the part left the ground
};

}  // namespace blaberus::seam
