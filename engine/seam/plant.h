#pragma once
// The one seam between control and the world (as ros2_control's hardware interface): the
// kinematic plant, the Bullet plant and the real robot all derive from Plant, and a controller
// sees only Sensors in and Commands out. What a plant accepts and measures is declared once, at
// construction (seam/interfaces.h), and never changes over a run.
//
// The public calls are non-virtual on purpose: validation of commands, the fault latch and the
// clock live here once, so no backend can forget to refuse a NaN duty or to stop after a fault.
// Backends implement the protected do_* hooks.
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "seam/clock.h"
#include "seam/commands.h"
#include "seam/interfaces.h"
#include "seam/plant_layout.h"
#include "seam/sensors.h"

namespace blaberus::seam {

enum class FaultKind {
  WrongInterface,  // a joint commanded through an interface the plant does not accept
  MissingCommand,  // a joint the controller never commanded
  OutOfRange,      // e.g. a valve duty outside [0, 1]
  NotFinite,       // NaN or infinity in a command
  LayoutMismatch,  // commands sized for another layout
  Injected,        // test fault (MockPlant)
  Simulation,      // the physics diverged, a constraint exploded, ...
  Hardware,        // transport lost, watchdog, sensor out of range, emergency stop
};
std::string_view to_string(FaultKind k);

struct Fault {
  Timestamp time;
  int joint = -1;  // -1 when the fault concerns the whole plant
  FaultKind kind = FaultKind::Hardware;
  std::string message;  // a full sentence, naming the joint where there is one
  std::string str() const;  // "t=1.234 s: message"
};

// What safe_state() does with the air: close every valve and keep the air in the muscles (the
// robot holds its posture, the default), or open the outlets and vent (the robot goes limp).
enum class SafeStateMode { HoldAir, Vent };

class Plant {
 public:
  // Throws InputError for a declaration that does not fit its layout.
  Plant(PlantInterfaces interfaces, Clock clock);
  virtual ~Plant() = default;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  const std::string& name() const { return interfaces_.name; }  // "kinematic", "bullet", "hardware"
  const PlantLayout& layout() const { return interfaces_.layout; }
  const PlantInterfaces& interfaces() const { return interfaces_; }
  const Clock& clock() const { return clock_; }
  Ticks now() const { return now_; }

  // The command interfaces this plant accepts on `joint` and the sensors it has there.
  InterfaceSet accepts(int joint) const { return interfaces_.accepts.at(static_cast<std::size_t>(joint)); }
  JointSensorSet measures(int joint) const { return interfaces_.measures.at(static_cast<std::size_t>(joint)); }

  // Clears `out`, stamps it with now() and lets the backend fill what it measures; a reading the
  // plant did not declare is dropped, so a controller never comes to rely on one. Allowed in a
  // fault state, so the last readings can be inspected. `out` must be sized from layout().
  void read(Sensors& out);

  // Validates the whole command set first (size, a command on every joint, an accepted
  // interface, finite values, duties in [0, 1]); on the first violation it raises a fault and
  // forwards nothing, so hardware never sees half of a bad command. Throws RunError when called
  // in a fault state or after safe_state(): that is a bug in the caller, not in the input.
  void write(const Commands& cmd);

  // Moves plant time forward by n base ticks (hardware waits for them). A backend may stop
  // early by raising a fault; now() then tells where. Throws RunError in a fault state.
  void advance(Ticks n);

  // Puts the actuators into the configured safe state and latches: further write() calls are
  // refused until reset(). Allowed at any time, including in a fault state.
  void safe_state();
  SafeStateMode safe_mode() const { return safe_mode_; }
  void set_safe_mode(SafeStateMode m) { safe_mode_ = m; }
  bool in_safe_state() const { return in_safe_state_; }

  // Back to the initial state at tick 0; clears faults and the safe-state latch.
  void reset();

  bool faulted() const { return !faults_.empty(); }
  const std::vector<Fault>& faults() const { return faults_; }
  // Called on every fault as it is raised (a run writes it to events.jsonl and the manifest).
  void on_fault(std::function<void(const Fault&)> listener) { listener_ = std::move(listener); }

 protected:
  virtual void do_read(Sensors& out) = 0;          // `out` is cleared and stamped
  virtual void do_write(const Commands& cmd) = 0;  // `cmd` passed validation
  virtual Ticks do_advance(Ticks n) = 0;           // ticks actually advanced; < n only after a fault
  virtual void do_safe_state(SafeStateMode mode) = 0;
  virtual void do_reset() = 0;

  // Backends report problems here, from the control thread (a hardware plant with its own I/O
  // thread hands them over inside do_advance). `at` defaults to now().
  void raise_fault(FaultKind kind, int joint, std::string message);
  void raise_fault_at(Ticks at, FaultKind kind, int joint, std::string message);

  // Before a run only (the mock plant's tests): what `joint` accepts from now on.
  void redeclare_accepts(int joint, InterfaceSet accepts);

 private:
  bool validate(const Commands& cmd);
  void refuse_if_faulted(std::string_view call) const;
  void drop_undeclared(Sensors& out) const;

  PlantInterfaces interfaces_;
  Clock clock_;
  bool drops_readings_ = false;  // some joint or foot lacks a sensor: read() must mask
  Ticks now_ = 0;
  SafeStateMode safe_mode_ = SafeStateMode::HoldAir;
  bool in_safe_state_ = false;
  std::vector<Fault> faults_;
  std::function<void(const Fault&)> listener_;
};

}  // namespace blaberus::seam
