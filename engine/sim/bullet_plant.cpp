#include "sim/bullet_plant.h"

#include <fmt/format.h>

#include <cmath>

#include "common/errors.h"

namespace blaberus::sim {

double standard_litres(double kg) { return kg / 1.2041 * 1000.0; }  // ANR density 1.2041 kg/m^3

seam::PlantInterfaces BulletPlant::declaration(seam::PlantLayout layout, bool pneumatics) {
  using seam::CommandInterface, seam::JointSensor;
  const seam::InterfaceSet accepts = pneumatics ? (CommandInterface::ValveDuty | CommandInterface::Torque) : seam::InterfaceSet(CommandInterface::Torque);
  // No JointSensor::Velocity: Robot V measures none (seed sections 1, 8.1).
  const seam::JointSensorSet measures = pneumatics ? (JointSensor::Angle | seam::kLinePressures) : seam::JointSensorSet(JointSensor::Angle);
  return seam::PlantInterfaces::uniform("bullet", std::move(layout), accepts, measures, seam::FootSensor::Contact | seam::FootSensor::Force);
}

BulletPlant::BulletPlant(const model::Model& model, const pneumatics::PneumaticModel* pm, const RobotDynamics& rd,
                         BulletPlantOptions options, const std::vector<GroundPiece>& ground, seam::Clock clock)
    : Plant(declaration(seam::layout_of(model), pm != nullptr), clock), pm_(pm), o_(std::move(options)) {
  const auto n = static_cast<std::size_t>(layout().joint_count());
  if (rd.links.size() != n) throw InputError("bullet plant: the dynamics have a different number of joints than the model");
  if (pm_ && static_cast<std::size_t>(pm_->joint_count()) != n)
    throw InputError("bullet plant: the pneumatics drive a different number of joints than the model");
  if (!o_.initial_q.empty() && o_.initial_q.size() != n)
    throw InputError(fmt::format("bullet plant: {} initial angles for {} joints", o_.initial_q.size(), n));
  if (!o_.initial_gauge.empty() && pm_ && o_.initial_gauge.size() != static_cast<std::size_t>(pm_->line_count()))
    throw InputError("bullet plant: initial pressures are not one per pressure line");
  o_.world.fixed_base = o_.mode == BodyMode::Held;
  o_.world.joint_damping = o_.joint_damping;
  world_ = std::make_unique<BulletWorld>(rd, o_.world, ground);
  q_.assign(n, 0.0);
  qdot_.assign(n, 0.0);
  tau_.assign(n, 0.0);
  tau_pneu_.assign(n, 0.0);
  torque_cmd_.assign(n, 0.0);
  torque_mode_.assign(n, 0);
  duties_.assign(4 * n, 0.0);
  com_prev_.assign(n, Eigen::Vector3d::Zero());
  do_reset();
}

BulletPlant::~BulletPlant() = default;

void BulletPlant::restart_from(std::vector<double> q, const Eigen::Isometry3d& body, std::vector<double> gauge) {
  if (q.size() != q_.size()) throw InputError("bullet plant: restart_from needs one angle per joint");
  if (!gauge.empty() && pm_ && gauge.size() != static_cast<std::size_t>(pm_->line_count()))
    throw InputError("bullet plant: initial pressures are not one per pressure line");
  o_.initial_q = std::move(q);
  o_.initial_body = body;
  o_.initial_gauge = std::move(gauge);
  reset();
}

void BulletPlant::do_reset() {
  const auto n = q_.size();
  const std::vector<double> q0 = o_.initial_q.empty() ? std::vector<double>(n, 0.0) : o_.initial_q;
  world_->set_state(o_.initial_body, q0);
  q_ = q0;
  std::fill(qdot_.begin(), qdot_.end(), 0.0);
  std::fill(tau_.begin(), tau_.end(), 0.0);
  std::fill(duties_.begin(), duties_.end(), 0.0);
  std::fill(torque_mode_.begin(), torque_mode_.end(), 0);
  if (pm_) ps_ = pneumatics::initial_state(*pm_, q_, o_.initial_gauge);
  for (std::size_t i = 0; i < n; ++i) com_prev_[i] = world_->link_com(static_cast<int>(i));
  body_prev_ = world_->body_pose().translation();
  part_on_.assign(n + 1, 0);
  events_.clear();
  air_used_ = 0;
  last_read_ = 0;
  if (o_.sensor_reset) o_.sensor_reset();
}

void BulletPlant::do_read(seam::Sensors& out) {
  for (int j = 0; j < out.joint_count(); ++j) {
    auto& js = out.joint(j);
    js.angle = q_[static_cast<std::size_t>(j)];
    if (pm_) {
      js.flexor_pressure = ps_.lines[static_cast<std::size_t>(2 * j)].pressure;
      js.extensor_pressure = ps_.lines[static_cast<std::size_t>(2 * j + 1)].pressure;
    }
  }
  const auto& touching = feet_touching();
  const auto& force = foot_normal_forces();
  for (int l = 0; l < out.foot_count(); ++l) {
    out.foot(l).contact = touching[static_cast<std::size_t>(l)] != 0;
    out.foot(l).force = force[static_cast<std::size_t>(l)];
  }
  if (o_.sensor_filter) o_.sensor_filter(out, out.time.seconds - last_read_);
  last_read_ = out.time.seconds;
}

void BulletPlant::do_write(const seam::Commands& cmd) {
  for (int j = 0; j < cmd.joint_count(); ++j) {
    const auto& c = cmd.joint(j);
    const auto jj = static_cast<std::size_t>(j);
    torque_mode_[jj] = c.mode == seam::CommandInterface::Torque;
    torque_cmd_[jj] = c.torque;
    for (int v = 0; v < seam::kValvesPerJoint; ++v) duties_[4 * jj + static_cast<std::size_t>(v)] = torque_mode_[jj] ? 0.0 : c.duty[static_cast<std::size_t>(v)];
  }
  if (pm_) pneumatics::set_duties(*pm_, ps_, duties_);
}

const std::vector<char>& BulletPlant::feet_touching() const { return world_->contacts().foot_touching; }

const std::vector<double>& BulletPlant::foot_normal_forces() const { return world_->contacts().foot_normal_force; }

seam::Ticks BulletPlant::do_advance(seam::Ticks n) {
  const double dt = clock().tick_seconds();
  const double g = o_.world.gravity;
  const Eigen::Vector3d support =
      o_.mode == BodyMode::Supported ? Eigen::Vector3d(0, 0, o_.support_fraction * world_->dynamics().total_mass() * g) : Eigen::Vector3d::Zero();
  for (seam::Ticks k = 0; k < n; ++k) {
    if (pm_) {
      const double drawn_before = ps_.supply_mass;  // summed over every substep, not the last one's flow
      pneumatics::advance(*pm_, o_.pneumatic, ps_, q_, qdot_, dt, tau_pneu_);
      air_used_ += ps_.supply_mass - drawn_before;
    }
    for (std::size_t j = 0; j < q_.size(); ++j)
      tau_[j] = torque_mode_[j] || !pm_ ? torque_cmd_[j] : tau_pneu_[j];  // the joint damping is the world's
    world_->step(dt, tau_, support);
    for (std::size_t j = 0; j < q_.size(); ++j) {
      q_[j] = world_->q(static_cast<int>(j));
      qdot_[j] = world_->qdot(static_cast<int>(j));
    }
    const seam::Ticks at = now() + k + 1;
    track_contacts(clock().seconds(at));
    if (!check_divergence(at)) return k + 1;
  }
  return n;
}

void BulletPlant::track_contacts(double t) {
  auto& on = part_now_;
  on.assign(part_on_.size(), 0);
  for (const auto& p : world_->contacts().parts) on[static_cast<std::size_t>(p.link + 1)] = 1;
  for (std::size_t i = 0; i < on.size(); ++i) {
    if (on[i] == part_on_[i]) continue;
    const int link = static_cast<int>(i) - 1;
    seam::ContactEvent e;
    e.t = t;
    e.start = on[i] != 0;
    if (link < 0) {
      e.part = "body";
    } else {
      const auto& l = world_->dynamics().links[static_cast<std::size_t>(link)];
      e.leg = l.leg;
      e.part = l.part;
    }
    events_.push_back(std::move(e));
    part_on_[i] = on[i];
  }
}

bool BulletPlant::check_divergence(seam::Ticks at) {
  const double dt = clock().tick_seconds();
  const Eigen::Isometry3d body = world_->body_pose();
  const auto fail = [&](int joint, const std::string& what) {
    raise_fault_at(at, seam::FaultKind::Simulation, joint, "the simulation diverged: " + what + "; the run stops here and keeps what it recorded");
    return false;
  };
  if (!body.matrix().allFinite()) return fail(-1, "the body pose is not finite");
  for (std::size_t j = 0; j < q_.size(); ++j) {
    if (!std::isfinite(q_[j]) || !std::isfinite(qdot_[j]))
      return fail(static_cast<int>(j), fmt::format("joint {} angle or rate is not finite", layout().joint_name(static_cast<int>(j))));
    if (std::abs(qdot_[j]) > o_.limits.max_joint_velocity)
      return fail(static_cast<int>(j), fmt::format("joint {} turns at {:.1f} rad/s, beyond dynamics.divergence.max_joint_velocity ({:.1f} rad/s)",
                                                   layout().joint_name(static_cast<int>(j)), qdot_[j], o_.limits.max_joint_velocity));
  }
  // Translational kinetic energy of every rigid body, from its motion over the step: enough to
  // catch a run-away without Bullet's internals.
  const Eigen::Vector3d bp = body.translation();
  double ke = 0.5 * world_->dynamics().body_mass * ((bp - body_prev_) / dt).squaredNorm();
  body_prev_ = bp;
  for (std::size_t i = 0; i < q_.size(); ++i) {
    const Eigen::Vector3d c = world_->link_com(static_cast<int>(i));
    ke += 0.5 * world_->dynamics().links[i].mass * ((c - com_prev_[i]) / dt).squaredNorm();
    com_prev_[i] = c;
  }
  if (!std::isfinite(ke) || ke > o_.limits.max_kinetic_energy)
    return fail(-1, fmt::format("kinetic energy {:.1f} J, beyond dynamics.divergence.max_kinetic_energy ({:.1f} J)", ke, o_.limits.max_kinetic_energy));
  return true;
}

void BulletPlant::do_safe_state(seam::SafeStateMode mode) {
  if (!pm_) {
    std::fill(torque_cmd_.begin(), torque_cmd_.end(), 0.0);
    return;
  }
  for (std::size_t j = 0; j < q_.size(); ++j) {
    torque_mode_[j] = 0;
    for (int m = 0; m < 2; ++m) {
      duties_[4 * j + 2 * static_cast<std::size_t>(m)] = 0.0;
      duties_[4 * j + 2 * static_cast<std::size_t>(m) + 1] = mode == seam::SafeStateMode::Vent ? 1.0 : 0.0;
    }
  }
  pneumatics::set_duties(*pm_, ps_, duties_);
}

}  // namespace blaberus::sim
