#pragma once
// Layouts shared by the seam tests. The real one comes from the model; these mirror Robot V
// (front legs 5 joints, middle 4, rear 3: 24 joints) and a small 3-joint rig.
#include "seam/plant_layout.h"

namespace blaberus::seam::testing {

inline PlantLayout robot_v_layout() {
  const std::vector<std::string> front{"gamma", "beta", "alpha", "cf", "ft"};
  const std::vector<std::string> middle{"beta", "alpha", "cf", "ft"};
  const std::vector<std::string> rear{"beta", "cf", "ft"};
  return make_layout({{"RF", front}, {"RM", middle}, {"RR", rear}, {"LF", front}, {"LM", middle}, {"LR", rear}});
}

inline PlantLayout three_joint_layout() { return make_layout({{"RR", {"beta", "cf", "ft"}}}); }

}  // namespace blaberus::seam::testing
