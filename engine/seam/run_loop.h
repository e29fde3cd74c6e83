#pragma once
// The control loop over a plant: at every control tick read sensors -> controller -> write
// commands -> advance the plant by one control period. The loop owns the Sensors and Commands
// buffers (allocated once from the layout), so a tick allocates nothing.
//
// It never throws: a plant fault, an exception from the controller or the plant, and an external
// stop request all end the run with a status, and the plant is put into its safe state first.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "seam/clock.h"
#include "seam/plant.h"

namespace blaberus::seam {

// The controller: called once per control tick with fresh sensors; fills the commands it wants
// (previous values persist, see Commands).
using Controller = std::function<void(const Sensors&, Commands&)>;

// What an observer (the recorder) sees each control tick, after the controller and before the
// write, so the command that caused a write fault is still recorded.
struct StepView {
  std::int64_t step;  // 0, 1, 2, ... within this run
  Timestamp time;     // of the sensor reading
  const Sensors& sensors;
  const Commands& commands;
};
using StepObserver = std::function<void(const StepView&)>;

enum class RunStatus {
  Completed,    // ran the whole duration
  Faulted,      // the plant raised a fault; see RunResult::faults
  Interrupted,  // the stop flag was set (SIGINT in the CLI)
  Failed,       // the controller, observer or plant threw; see RunResult::error
};
std::string_view to_string(RunStatus s);

struct RunResult {
  RunStatus status = RunStatus::Completed;
  Ticks start = 0, end = 0;  // plant time at start and at the end of the run
  std::int64_t steps = 0;    // controller invocations
  std::vector<Fault> faults;
  std::string error;
  bool ok() const { return status == RunStatus::Completed; }
  std::string summary() const;  // one line for the terminal and the manifest
};

struct RunOptions {
  Ticks duration = 0;                        // base ticks from the plant's current time
  const std::atomic<bool>* stop = nullptr;   // polled before every control tick
  // A clean finish also ends in the safe state by default: the real robot must not be left
  // with its last valve duties applied. A simulation study may turn this off.
  bool safe_state_at_end = true;
};

class RunLoop {
 public:
  RunLoop(Plant& plant, Rate control);

  Plant& plant() { return plant_; }
  const Rate& control_rate() const { return control_; }
  Sensors& sensors() { return sensors_; }
  Commands& commands() { return commands_; }  // set initial commands here before run()

  // Control ticks happen at start, start + p, ...; a duration that is not a whole number of
  // control periods ends with one shorter advance.
  RunResult run(const RunOptions& options, const Controller& controller, const StepObserver& observer = {});

 private:
  Plant& plant_;
  Rate control_;
  Sensors sensors_;
  Commands commands_;
};

}  // namespace blaberus::seam
