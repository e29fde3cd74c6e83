#pragma once
// The air ramps around a run on the real robot (hardware.pressurisation): before the controller
// starts, every line's demand rises from what it reads to the start pose's precharge; after a
// normal end it falls to the atmosphere, and only then does the plant go to its safe state. A
// fault or a signal during either ramp ends it in the safe state at once, as in the run itself.
// Each ramp's rows go to pressurisation.csv in the run folder (phase, t from the ramp's start, per
// line the demand and the reading, kPa gauge, per joint the angle read, degrees) and its summary to
// walking_metrics.json.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/pressure_ramp.h"
#include "seam/plant.h"
#include "seam/run_loop.h"

namespace blaberus::assemble {

struct AirRamps {
  std::vector<double> target;  // per line [Pa, absolute]: the start pose's precharge
  double atmosphere = 101325;  // [Pa]
  control::PressureRampSettings up, down;
  double tolerance = 20e3;     // [Pa]: a line further from its target at a ramp's end is reported
  // The plant's soft limits, off for the way up: a leg hanging on its stop beyond a soft limit
  // still gets the start pose's co-contraction air (the line pressure limit stays).
  std::function<void(bool)> soft_limits;
  nlohmann::json results = nlohmann::json::object();  // "up", "down": what each ramp did
};

struct AirRampRun {
  seam::Plant& plant;
  const std::atomic<bool>* stop = nullptr;
  int decimation = 1;          // control ticks per row of pressurisation.csv
  std::filesystem::path csv;   // empty: no file
};

// Runs one ramp ("up" to ramps.target, "down" to the atmosphere) and records its summary in
// ramps.results[phase]. The down ramp ends in the plant's safe state, the up ramp leaves the
// valves as its last tick set them (the controller's first tick follows).
seam::RunResult run_air_ramp(AirRamps& ramps, const std::string& phase, const AirRampRun& how);

}  // namespace blaberus::assemble
