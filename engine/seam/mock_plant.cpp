#include "seam/mock_plant.h"

namespace blaberus::seam {

MockPlant::MockPlant(PlantLayout layout, Clock clock, MockPlantOptions options)
    : Plant(PlantInterfaces::uniform(options.name, layout, options.accepts, options.measures, options.feet), clock), state_(layout) {
  do_reset();
  resets_ = 0;  // construction is not a reset call
}

void MockPlant::inject_fault_at(Ticks at, std::string message) {
  fault_at_ = at;
  fault_message_ = std::move(message);
}

void MockPlant::do_read(Sensors& out) {
  ++reads_;
  // Element-wise so `out` keeps its timestamp and its storage (no allocation).
  for (int j = 0; j < out.joint_count(); ++j) out.joint(j) = state_.joint(j);
  for (int l = 0; l < out.foot_count(); ++l) out.foot(l) = state_.foot(l);
}

void MockPlant::do_write(const Commands& cmd) {
  writes_.push_back(WriteCall{now(), cmd});
  last_ = cmd;
}

Ticks MockPlant::do_advance(Ticks n) {
  const bool fire = fault_at_ && *fault_at_ >= now() && *fault_at_ <= now() + n;
  const Ticks done = fire ? *fault_at_ - now() : n;
  // The ideal servo: position targets are reached within the step.
  if (last_)
    for (int j = 0; j < last_->joint_count(); ++j)
      if (last_->joint(j).mode == CommandInterface::Position) state_.joint(j).angle = last_->joint(j).position;
  advances_.push_back(AdvanceCall{now(), n, done});
  if (fire) {
    const Ticks at = *fault_at_;
    fault_at_.reset();
    raise_fault_at(at, FaultKind::Injected, -1, fault_message_);
  }
  return done;
}

void MockPlant::do_reset() {
  ++resets_;
  state_.clear();
  for (auto& j : state_.joints()) j.angle = 0.0;
  last_.reset();
}

}  // namespace blaberus::seam
