#pragma once
// A plant for tests, like ros2_control's mock components: accepts what it is told to accept,
// echoes position targets into the joint angles it reports (an ideal, instant servo), records
// every call, and can be told to fault at a given tick. No physics, no threads, deterministic.
#include <optional>
#include <string>
#include <vector>

#include "seam/plant.h"

namespace blaberus::seam {

struct MockPlantOptions {
  std::string name = "mock";
  InterfaceSet accepts = CommandInterface::Position;  // on every joint, unless set_accepts() says otherwise
  JointSensorSet measures = JointSensor::Angle | JointSensor::Velocity | kLinePressures;  // on every joint
  FootSensorSet feet = FootSensor::Contact | FootSensor::Force;                           // on every foot
};

class MockPlant : public Plant {
 public:
  MockPlant(PlantLayout layout, Clock clock, MockPlantOptions options = {});

  void set_accepts(int joint, InterfaceSet s) { redeclare_accepts(joint, s); }

  // One-shot: when plant time reaches `at`, advance() stops there and raises an Injected fault.
  void inject_fault_at(Ticks at, std::string message = "injected fault");

  // What the next read() reports besides echoed angles (pressures, contacts, ...). Angles
  // start present at 0 rad; set a field to std::nullopt to make it absent.
  Sensors& readings() { return state_; }

  struct WriteCall {
    Ticks at;
    Commands commands;  // a copy of what was forwarded (validated writes only)
  };
  struct AdvanceCall {
    Ticks from;
    Ticks requested;
    Ticks done;
  };
  const std::vector<WriteCall>& writes() const { return writes_; }
  const std::vector<AdvanceCall>& advances() const { return advances_; }
  const std::vector<SafeStateMode>& safe_state_calls() const { return safe_calls_; }
  int read_count() const { return reads_; }
  int reset_count() const { return resets_; }

 protected:
  void do_read(Sensors& out) override;
  void do_write(const Commands& cmd) override;
  Ticks do_advance(Ticks n) override;
  void do_safe_state(SafeStateMode mode) override { safe_calls_.push_back(mode); }
  void do_reset() override;

 private:
  Sensors state_;
  std::optional<Commands> last_;  // the command being "tracked"
  std::optional<Ticks> fault_at_;
  std::string fault_message_;
  std::vector<WriteCall> writes_;
  std::vector<AdvanceCall> advances_;
  std::vector<SafeStateMode> safe_calls_;
  int reads_ = 0, resets_ = 0;
};

}  // namespace blaberus::seam
