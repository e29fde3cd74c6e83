#include "seam/run_loop.h"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <utility>

namespace blaberus::seam {

std::string_view to_string(RunStatus s) {
  switch (s) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Faulted: return "faulted";
    case RunStatus::Interrupted: return "interrupted";
    case RunStatus::Failed: return "failed";
  }
  return "unknown";
}

std::string RunResult::summary() const {
  std::string s = fmt::format("{} after {} ticks ({} control steps)", to_string(status), end - start, steps);
  if (!faults.empty()) s += ": " + faults.front().str();
  if (!error.empty()) s += ": " + error;
  return s;
}

RunLoop::RunLoop(Plant& plant, Rate control)
    : plant_(plant), control_(std::move(control)), sensors_(plant.layout()), commands_(plant.layout()) {}

RunResult RunLoop::run(const RunOptions& options, const Controller& controller, const StepObserver& observer) {
  RunResult r;
  r.start = plant_.now();
  const Ticks end = r.start + std::max<Ticks>(options.duration, 0);
  try {
    while (!plant_.faulted() && plant_.now() < end) {
      if (options.stop && options.stop->load(std::memory_order_relaxed)) {
        r.status = RunStatus::Interrupted;
        break;
      }
      plant_.read(sensors_);
      controller(sensors_, commands_);
      ++r.steps;
      if (observer) observer(StepView{r.steps - 1, sensors_.time, sensors_, commands_});
      plant_.write(commands_);
      if (plant_.faulted()) break;
      plant_.advance(std::min(control_.period(), end - plant_.now()));
    }
  } catch (const std::exception& e) {
    r.status = RunStatus::Failed;
    r.error = e.what();
  } catch (...) {
    r.status = RunStatus::Failed;
    r.error = "unknown exception";
  }
  // A fault outranks whatever else happened: it is the reason the run ended.
  if (plant_.faulted()) {
    r.status = RunStatus::Faulted;
    r.faults = plant_.faults();
  }
  if (r.status != RunStatus::Completed || options.safe_state_at_end) {
    try {
      plant_.safe_state();
    } catch (const std::exception& e) {
      if (r.status == RunStatus::Completed) r.status = RunStatus::Failed;
      r.error += (r.error.empty() ? "" : "; ") + std::string("safe state failed: ") + e.what();
    }
  }
  r.end = plant_.now();
  return r;
}

}  // namespace blaberus::seam
