#include "sim/kinematic_plant.h"

#include <cmath>

#include "common/errors.h"

namespace blaberus::sim {

seam::PlantInterfaces KinematicPlant::declaration(seam::PlantLayout layout) {
  return seam::PlantInterfaces::uniform("kinematic", std::move(layout), seam::CommandInterface::Position,
                                        seam::JointSensor::Angle | seam::JointSensor::Velocity, {});
}

KinematicPlant::KinematicPlant(seam::PlantLayout layout, seam::Clock clock, KinematicPlantOptions options)
    : Plant(declaration(std::move(layout)), clock), o_(std::move(options)) {
  if (!o_.initial.empty() && static_cast<int>(o_.initial.size()) != this->layout().joint_count())
    throw InputError("kinematic plant: " + std::to_string(o_.initial.size()) + " initial angles for " +
                     std::to_string(this->layout().joint_count()) + " joints");
  if (!(o_.lag >= 0.0) || o_.delay < 0) throw InputError("kinematic plant: lag and delay must not be negative");
  do_reset();
}

void KinematicPlant::do_reset() {
  const auto n = static_cast<std::size_t>(layout().joint_count());
  angle_ = o_.initial.empty() ? std::vector<double>(n, 0.0) : o_.initial;
  rate_.assign(n, 0.0);
  target_ = angle_;
  has_target_ = false;
  pending_.clear();
}

void KinematicPlant::do_read(seam::Sensors& out) {
  for (int j = 0; j < out.joint_count(); ++j) {
    out.joint(j).angle = angle_[static_cast<std::size_t>(j)];
    out.joint(j).velocity = rate_[static_cast<std::size_t>(j)];
  }
}

void KinematicPlant::do_write(const seam::Commands& cmd) {
  if (o_.delay == 0) {
    for (int j = 0; j < cmd.joint_count(); ++j) target_[static_cast<std::size_t>(j)] = cmd.joint(j).position;
    has_target_ = true;
    return;
  }
  Pending p{now() + o_.delay, std::vector<double>(static_cast<std::size_t>(cmd.joint_count()))};
  for (int j = 0; j < cmd.joint_count(); ++j) p.target[static_cast<std::size_t>(j)] = cmd.joint(j).position;
  pending_.push_back(std::move(p));
}

void KinematicPlant::follow(seam::Ticks n) {
  if (n <= 0 || !has_target_) return;
  const double dt = clock().tick_seconds() * static_cast<double>(n);
  // Exact solution of the lag over a span with a constant target.
  const double keep = o_.lag > 0.0 ? std::exp(-dt / o_.lag) : 0.0;
  for (std::size_t j = 0; j < angle_.size(); ++j) {
    const double next = target_[j] + (angle_[j] - target_[j]) * keep;
    rate_[j] = (next - angle_[j]) / dt;
    angle_[j] = next;
  }
}

seam::Ticks KinematicPlant::do_advance(seam::Ticks n) {
  seam::Ticks t = now();
  const seam::Ticks end = now() + n;
  while (t < end) {
    seam::Ticks until = end;
    if (!pending_.empty() && pending_.front().at > t && pending_.front().at < end) until = pending_.front().at;
    if (!pending_.empty() && pending_.front().at <= t) until = t;
    follow(until - t);
    t = until;
    while (!pending_.empty() && pending_.front().at <= t) {
      target_ = std::move(pending_.front().target);
      has_target_ = true;
      pending_.pop_front();
    }
  }
  return n;
}

}  // namespace blaberus::sim
