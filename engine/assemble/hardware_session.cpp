#include "assemble/hardware_session.h"

#include <cmath>

#include "assemble/hardware_rig.h"
#include "assemble/scenario_pneumatics.h"
#include "common/errors.h"

namespace blaberus::assemble {
namespace {

seam::PlantLayout checked_layout(const dsl::LoadedScenario& loaded, const model::Model& model) {
  if (!loaded.scenario.robot.pneumatics)
    throw InputError(dsl::source_of(loaded, "robot"), "robot", "the hardware tools drive valves: the robot needs a pneumatics block", "robot: robots/robot5.yaml");
  return seam::layout_of(model);
}

}  // namespace

HardwareSession::HardwareSession(const dsl::LoadedScenario& loaded, const model::Model& model, HardwareSessionOptions o)
    : sensors_(checked_layout(loaded, model)), commands_(seam::layout_of(model)) {
  pm_ = scenario_pneumatics(loaded, model, false);
  auto setup = hardware_setup(loaded, model, *pm_);
  setup.options.stop_on_implausible = o.stop_on_implausible;
  setup.options.dry_run = false;  // a tool's pulses are its purpose; hw check and monitor send nothing but closed valves
  auto board = hardware_board(loaded, setup);
  plant_ = std::make_unique<hardware::HardwarePlant>(seam::layout_of(model), std::move(setup.map), std::move(*setup.calibration), std::move(board),
                                                     setup.options);
  plant_->set_soft_limits(o.soft_limits);  // the guard's own switch, as the air ramp uses it
  realtime_warning_ = plant_->open();
  plant_->read(sensors_);
}

HardwareSession::~HardwareSession() {
  try {
    safe_state();
  } catch (...) {
    // The board's own watchdog closes its valves when the commands stop.
  }
}

double HardwareSession::period() const { return plant_->options().period; }
double HardwareSession::seconds() const { return plant_->clock().seconds(plant_->now()); }

bool HardwareSession::cycle(std::span<const double> duties) {
  if (plant_->faulted() || plant_->in_safe_state() || interrupted_) return false;
  if (stop_ && stop_->load()) {
    interrupted_ = true;
    safe_state();
    return false;
  }
  for (int j = 0; j < commands_.joint_count(); ++j) {
    std::array<double, seam::kValvesPerJoint> d{};
    for (int k = 0; k < seam::kValvesPerJoint; ++k) d[static_cast<std::size_t>(k)] = duties[static_cast<std::size_t>(j * seam::kValvesPerJoint + k)];
    commands_.set_duties(j, d);
  }
  plant_->write(commands_);
  if (!plant_->faulted()) plant_->advance(1);
  plant_->read(sensors_);
  if (plant_->faulted()) {
    safe_state();
    return false;
  }
  return true;
}

bool HardwareSession::hold(double seconds, std::span<const double> duties) {
  const auto n = static_cast<long>(std::lround(seconds / period()));
  for (long i = 0; i < std::max(1L, n); ++i)
    if (!cycle(duties)) return false;
  return true;
}

void HardwareSession::safe_state() {
  if (!plant_->in_safe_state()) plant_->safe_state();
}

std::string HardwareSession::fault() const {
  if (!plant_->faults().empty()) return plant_->faults().front().str();
  if (interrupted_) return "interrupted";
  return {};
}

}  // namespace blaberus::assemble
