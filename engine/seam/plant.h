#pragma once
// The one seam between control and the world (as ros2_control's hardware interface): the
// kinematic plant, the Bullet plant and the real robot all derive from Plant, and a controller
// sees only Sensors in and Commands out.
//
// The public calls are non-virtual on purpose: validation of commands, the fault latch and the
// clock live here once, so no backend can forget to refuse a NaN duty or to stop after a fault.
// Backends implement the protected do_* hooks.
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/clock.h"
#include "sim/commands.h"
#include "sim/plant_layout.h"
#include "sim/sensors.h"

namespace blaberus::sim {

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
  Plant(std::string name, PlantLayout layout, Clock clock);
  virtual ~Plant() = default;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  const std::string& name() const { return name_; }  // "kinematic", "bullet", "hardware"
  const PlantLayout& layout() const { return layout_; }
  const Clock& clock() const { return clock_; }
  Ticks now() const { return now_; }

  // The command interfaces this plant accepts on `joint`. Constant over a run.
  virtual InterfaceSet accepts(int joint) const = 0;

  // Clears `out`, stamps it with now() and lets the backend fill what it measures. Allowed in
  // a fault state, so the last readings can be inspected. `out` must be sized from layout().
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
  // Called on every fault as it is raised (e.g. the recorder marks it, the CLI prints it).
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

 private:
  bool validate(const Commands& cmd);
  void refuse_if_faulted(std::string_view call) const;

  std::string name_;
  PlantLayout layout_;
  Clock clock_;
  Ticks now_ = 0;
  SafeStateMode safe_mode_ = SafeStateMode::HoldAir;
  bool in_safe_state_ = false;
  std::vector<Fault> faults_;
  std::function<void(const Fault&)> listener_;
};

// What a controller produces, per joint (a controller may be able to produce several).
struct ControllerNeeds {
  std::string name;                  // "tripod+P"
  std::vector<InterfaceSet> joints;  // indexed like the plant layout's joints
  static ControllerNeeds uniform(std::string name, const PlantLayout& layout, InterfaceSet produces);
};

// Before a run: throws InputError unless, on every joint, the plant accepts at least one
// interface the controller produces. The message names the first bad joint, e.g. "controller
// 'tripod+P' commands valve duties but plant 'kinematic' accepts only position targets on joint
// RF.alpha (and 23 more joints)".
void check_compatible(const ControllerNeeds& controller, const Plant& plant);

}  // namespace blaberus::sim
