#pragma once
// The shipped Robot V with its compiled pneumatics, for the pneumatics and control tests.
#include <vector>

#include "pneumatics/pneumatic_model.h"
#include "test_support.h"

namespace blaberus::test {

struct PneumaticRobot {
  dsl::RobotConfig cfg;
  model::Model model;
  pneumatics::PneumaticModel pm;
};

inline PneumaticRobot pneumatic_robot5(dsl::ForceModelKind k = dsl::ForceModelKind::Sarosi,
                                       void (*edit)(dsl::RobotConfig&) = nullptr) {
  PneumaticRobot r;
  dsl::SourceMap sources;
  r.cfg = dsl::load_robot(robot5_file(), {}, &sources);
  if (edit) edit(r.cfg);
  r.model = model::compile_model(r.cfg, "", &sources);
  r.pm = pneumatics::compile_pneumatics(*r.cfg.pneumatics, r.model, k, &sources);
  return r;
}

// For tests of torque bookkeeping that want a vented muscle to give nothing: the shipped file has
// buckling on, so a vented muscle shorter than its rest length pushes with its residual force.
inline void without_buckling(dsl::RobotConfig& c) {
  for (auto& [name, t] : c.pneumatics->muscle_types) t.buckling.enabled = false;
}

inline std::vector<double> mid_rom(const pneumatics::PneumaticModel& pm) {
  std::vector<double> q;
  for (const auto& j : pm.joints) q.push_back(0.5 * (j.rom_min + j.rom_max));
  return q;
}

}  // namespace blaberus::test
