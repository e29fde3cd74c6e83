#pragma once
// One pressure line of the robot driven on the joint test stand with every joint clamped
// (sim::JointRigPlant, joint -1): a blocked chamber, the same for every run. The line follows a
// demand under its pressure loop (control::PressureLoop), or one of its valves is held fully open
// from a given time (the valve-limited reference); every other line holds its start pressure
// under its own loop. The pressure_step task's runs.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "control/pressure_loop.h"
#include "pneumatics/pneumatic_model.h"
#include "pneumatics/system.h"
#include "seam/plant_layout.h"

namespace blaberus::tasks {

struct PressureDemand {
  double gauge = 0;  // [Pa]
  double rate = 0;   // [Pa/s]
};

struct BlockedLineStand {
  const pneumatics::PneumaticModel* pm = nullptr;
  seam::PlantLayout layout;
  pneumatics::PneumaticOptions pneumatic;
  control::PressureLoopSettings loop;
  int line = 0;               // the line under test (model order)
  std::int64_t control_ticks = 1;  // substeps per control period
  std::vector<double> q;      // every joint's angle, held [rad]
  double others_gauge = 0;    // every other line's start pressure, held by its loop [Pa]
};

struct LineDrive {
  std::string name;              // "step_up_loop": the run's name in signals and errors
  double duration = 0;           // [s]
  double start_gauge = 0;        // the line's pressure at t = 0 [Pa]
  std::function<PressureDemand(double t)> demand;  // the line's demand (what is recorded)
  // >= 0: no loop on the line; from `full_from` on its inlet (0) or outlet (1) is commanded at
  // duty 1 and the other valve closed, before it both are closed.
  int full_valve = -1;
  double full_from = 0;  // [s]
};

struct LineRun {
  std::string name;
  std::vector<double> t, demand, pressure;  // every control tick from 0 to the duration: [s], [Pa gauge]
  std::uint64_t interlock_conflicts = 0;
  bool both_commanded = false;  // the line's inlet and outlet were ever commanded open together
  bool interrupted = false;     // `stop` ended it early
};

// Throws RunError when the stand faulted or a step threw.
LineRun run_blocked_line(const BlockedLineStand& stand, const LineDrive& drive, const std::atomic<bool>* stop);

}  // namespace blaberus::tasks
