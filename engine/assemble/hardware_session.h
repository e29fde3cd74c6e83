#pragma once
// The robot's I/O board opened outside a run, for the bring-up tools (blaberus hw check, valves,
// calibrate, monitor): the scenario's hardware plant (channel map, calibration, transport, the
// real-time loop), with every duty still passing its safety layer; the interlock on the wire path
// never lets an inlet and the outlet of one muscle open together. A session steps one control
// period at a time and ends in the plant's safe state, on a fault, a signal or its destructor.
#include <atomic>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "model/model.h"
#include "plant/hardware_plant.h"
#include "pneumatics/pneumatic_model.h"
#include "seam/commands.h"
#include "seam/sensors.h"

namespace blaberus::assemble {

struct HardwareSessionOptions {
  bool stop_on_implausible = false;  // tools show a flagged channel; a run stops on it
  bool soft_limits = true;           // false for calibration, which drives each joint to its stops
};

class HardwareSession {
 public:
  // InputError for a scenario the hardware backend refuses (as `blaberus validate` says), RunError
  // when the board does not answer within hardware.transport.connect_timeout.
  HardwareSession(const dsl::LoadedScenario& loaded, const model::Model& model, HardwareSessionOptions o);
  ~HardwareSession();

  hardware::HardwarePlant& plant() { return *plant_; }
  const hardware::HardwarePlant& plant() const { return *plant_; }
  const pneumatics::PneumaticModel& pneumatics() const { return *pm_; }
  const seam::Sensors& sensors() const { return sensors_; }
  const std::string& realtime_warning() const { return realtime_warning_; }
  int valve_count() const { return plant_->layout().valve_count(); }
  double period() const;    // [s]
  double seconds() const;   // session time [s]

  // One control period with these duties (engine valve order, seam::valve_index), then the newest
  // readings. False once the plant faulted (fault() says why) or `stop` is set; the valves are
  // in the safe state then.
  bool cycle(std::span<const double> duties);
  // Cycles for `seconds` with the same duties.
  bool hold(double seconds, std::span<const double> duties);
  // Closes every valve (or vents, as hardware.safe_state says) and latches.
  void safe_state();
  std::string fault() const;  // "" or what ended the session

  void set_stop(const std::atomic<bool>* stop) { stop_ = stop; }

 private:
  std::optional<pneumatics::PneumaticModel> pm_;
  std::unique_ptr<hardware::HardwarePlant> plant_;
  seam::Sensors sensors_;
  seam::Commands commands_;
  std::string realtime_warning_;
  const std::atomic<bool>* stop_ = nullptr;
  bool interrupted_ = false;
};

}  // namespace blaberus::assemble
