#include "control/stance_control.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.h"
#include "control/joint_control.h"
#include "ik/leg_derivatives.h"
#include "kinematics/forward.h"
#include "pneumatics/force_model.h"
#include "pneumatics/system.h"

namespace blaberus::control {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

double leg_mass(const model::LegModel& leg) {
  double m = leg.tarsus_mass;
  for (const auto& s : leg.segments) m += s.mass;
  return m;
}

// The rate of a line's volume: dV/dt = sum over muscles of A+(h) times the rate the muscle's
// span shortens (pneumatics::muscle_volume: dV/dh = l0 A+).
double volume_rate(const pneumatics::PneumaticModel& pm, const pneumatics::PressureLine& line, const double* q, const double* qdot) {
  double r = 0;
  for (const auto& m : line.muscles) {
    const auto f = pneumatics::force_terms(pm.types[at(m.type)], pm.force_model, pneumatics::muscle_contraction(m, q));
    double shorten = 0;  // l0 dh/dt
    for (const auto& s : m.spans) shorten += s.shortening * s.moment_arm * std::cos(s.mirror * q[s.joint] - s.reference) * s.mirror * qdot[s.joint];
    r += std::max(0.0, f.area) * shorten;
  }
  return r;
}

}  // namespace

StanceController::StanceController(const model::Model& model, const pneumatics::PneumaticModel& pm, StanceControlSettings s, double control_dt)
    : model_(&model), pm_(&pm), s_(s), dt_(control_dt), loop_(pm, s.loop), rates_(model.joint_count(), s.velocity_cutoff), pressure_rates_(pm.line_count(), s.velocity_cutoff) {
  if (!(control_dt > 0)) throw InputError("stance control: the control period must be positive");
  if (pm.joint_count() != model.joint_count()) throw InputError("stance control: the pneumatics and the model have different joints");
  const std::size_t nj = at(model.joint_count()), nl = model.legs.size();
  const double supply_gauge = pm.supply.regulator_absolute - pm.atmosphere;
  if (!(s_.max_gauge > 0) || s_.max_gauge > supply_gauge) s_.max_gauge = supply_gauge;
  q_.assign(nj, 0.0);
  qdot_.assign(nj, 0.0);
  torque_.assign(nj, 0.0);
  stiffness_.assign(nj, 0.0);
  have_q_.assign(nj, 0);
  p_gauge_.assign(at(pm.line_count()), std::numeric_limits<double>::quiet_NaN());
  demand_.assign(at(pm.line_count()), 0.0);
  force_mode_.assign(nl, 0);
  target_stance_.assign(nl, 0);
  w_.assign(nl, 0.0);
  feet_.assign(nl, Eigen::Vector3d::Zero());
  target_feet_.assign(nl, Eigen::Vector3d::Zero());
  forces_.force.assign(nl, Eigen::Vector3d::Zero());
  mass_ = model.total_mass;
}

seam::ControllerNeeds StanceController::needs(const seam::PlantLayout& layout) {
  return seam::ControllerNeeds::uniform("stance control", layout, seam::CommandInterface::ValveDuty, seam::JointSensor::Angle | seam::kLinePressures);
}

void StanceController::measure(const seam::Sensors& sensors, std::span<const double> q_target) {
  const model::Model& m = *model_;
  const double t = sensors.time.seconds;
  for (int j = 0; j < m.joint_count(); ++j) {
    const auto& a = sensors.joint(j).angle;
    have_q_[at(j)] = a.has_value();
    if (a) q_[at(j)] = *a;  // a dropout keeps the last angle
    qdot_[at(j)] = a ? rates_.update(j, *a, t) : rates_.estimate(j);
    const auto& js = sensors.joint(j);
    p_gauge_[2 * at(j)] = js.flexor_pressure ? *js.flexor_pressure - pm_->atmosphere : std::numeric_limits<double>::quiet_NaN();
    p_gauge_[2 * at(j) + 1] = js.extensor_pressure ? *js.extensor_pressure - pm_->atmosphere : std::numeric_limits<double>::quiet_NaN();
  }
  // The centre of mass: the body's own and each leg's mass at the middle of its points.
  double legs = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t l = 0; l < m.legs.size(); ++l) {
    const auto& leg = m.legs[l];
    const auto qs = std::span<const double>(q_).subspan(at(leg.first_joint), at(leg.dof()));
    const auto pose = kinematics::forward_kinematics(leg, qs);
    feet_[l] = pose.body_frame[4];
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (int p = 1; p < kinematics::LegPose::kPoints; ++p) mid += pose.body_frame[at(p)];
    const double ml = leg_mass(leg);
    sum += ml * mid / (kinematics::LegPose::kPoints - 1);
    legs += ml;
    target_feet_[l] = leg.attachment + kinematics::foot_position(leg, q_target.subspan(at(leg.first_joint), at(leg.dof())));
  }
  const double body = std::max(0.0, m.total_mass - legs);
  com_ = m.total_mass > 0 ? Eigen::Vector3d((body * m.body_com + sum) / m.total_mass) : Eigen::Vector3d::Zero();

  const BodyEstimate previous = body_;
  body_ = body_from_stance_feet(feet_, force_mode_, com_);
  target_body_ = body_from_stance_feet(target_feet_, target_stance_, com_);
  if (!body_.valid) ++n_.no_body_estimate;
  // Rates of height, roll and pitch: backward differences through the joints' low pass.
  const double dt = primed_ ? t - last_t_ : 0.0;
  if (body_.valid && previous.valid && dt > 0) {
    const double a = 1.0 - std::exp(-2.0 * M_PI * s_.velocity_cutoff * dt);
    height_rate_ += a * ((body_.height - previous.height) / dt - height_rate_);
    roll_rate_ += a * ((body_.roll - previous.roll) / dt - roll_rate_);
    pitch_rate_ += a * ((body_.pitch - previous.pitch) / dt - pitch_rate_);
  } else if (!body_.valid) {
    height_rate_ = roll_rate_ = pitch_rate_ = 0;
  }
  primed_ = true;
  last_t_ = t;
}

double StanceController::foot_ground_force(int leg_index, const Eigen::Vector3d& normal) const {
  const auto& leg = model_->legs[at(leg_index)];
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, ik::kMaxLegDof, 1> tau(leg.dof());
  for (int k = 0; k < leg.dof(); ++k) {
    const int j = leg.first_joint + k;
    const double pf = p_gauge_[2 * at(j)], pe = p_gauge_[2 * at(j) + 1];
    if (!std::isfinite(pf) || !std::isfinite(pe)) return 0.0;  // a line unread: no estimate this tick
    tau(k) = pair_model(*pm_, j, q_).torque(pf, pe);
  }
  ik::FootDerivatives d;
  ik::foot_derivatives(leg, std::span<const double>(q_).subspan(at(leg.first_joint), at(leg.dof())), d, false);
  const Eigen::Matrix3d jjt = d.J * d.J.transpose();
  const Eigen::Vector3d f = -jjt.ldlt().solve(d.J * tau);  // the ground's force on the foot those torques hold
  return f.allFinite() ? f.dot(normal) : 0.0;
}

void StanceController::switch_phases(std::span<const char> gait_stance) {
  const model::Model& m = *model_;
  const double rate = s_.blend > 0 ? dt_ / s_.blend : 1.0;
  for (std::size_t l = 0; l < m.legs.size(); ++l) {
    const bool commanded = l < gait_stance.size() && gait_stance[l];
    if (!force_mode_[l] && commanded) {
      // The ground this foot should meet: the plane through the other force-controlled feet,
      // else the planned one.
      const BodyEstimate& g = body_.valid ? body_ : target_body_;
      const Eigen::Vector3d up = g.valid ? g.normal : Eigen::Vector3d::UnitZ();
      const bool by_height = g.valid && g.normal.dot(feet_[l] - com_) + g.height <= s_.touchdown_height;
      const bool by_force = !by_height && foot_ground_force(static_cast<int>(l), up) >= s_.touchdown_force;
      if (by_height || by_force) {
        force_mode_[l] = 1;
        ++n_.touchdowns;
        ++(by_height ? n_.touchdowns_by_height : n_.touchdowns_by_force);
      }
    } else if (force_mode_[l] && !commanded) {
      force_mode_[l] = 0;
      ++n_.liftoffs;
    }
    w_[l] = std::clamp(w_[l] + (force_mode_[l] ? rate : -rate), 0.0, 1.0);
  }
}

void StanceController::leg_demands(int leg_index, std::span<const double> q_target) {
  const auto& leg = model_->legs[at(leg_index)];
  const double w = w_[at(leg_index)];
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, ik::kMaxLegDof, 1> support = Eigen::VectorXd::Zero(leg.dof());
  if (w > 0) {
    ik::FootDerivatives d;
    ik::foot_derivatives(leg, std::span<const double>(q_).subspan(at(leg.first_joint), at(leg.dof())), d, false);
    support = -d.J.transpose() * forces_.force[at(leg_index)];  // what the actuators hold the ground force with
  }
  for (int k = 0; k < leg.dof(); ++k) {
    const std::size_t j = at(leg.first_joint + k);
    const double e = q_target[j] - q_[j];
    const double sw = s_.swing.kp * e - s_.swing.kd * qdot_[j];
    const double st = support(k) + s_.stance.kp * e - s_.stance.kd * qdot_[j];
    torque_[j] = (1 - w) * sw + w * st;
    stiffness_[j] = (1 - w) * s_.swing.stiffness + w * s_.stance.stiffness;
  }
}

void StanceController::step(const seam::Sensors& sensors, std::span<const double> q_target, std::span<const char> gait_stance, seam::Commands& cmd,
                            std::span<double> duties) {
  const model::Model& m = *model_;
  const auto& pm = *pm_;
  for (std::size_t l = 0; l < m.legs.size(); ++l) target_stance_[l] = l < gait_stance.size() && gait_stance[l];
  measure(sensors, q_target);
  switch_phases(gait_stance);

  // The wrench the stance feet should give: the weight, and the planned plane's height and attitude.
  WrenchDemand wrench;
  if (body_.valid) {
    const double h_t = target_body_.valid ? target_body_.height : body_.height;
    const double roll_t = target_body_.valid ? target_body_.roll : 0.0, pitch_t = target_body_.valid ? target_body_.pitch : 0.0;
    wrench.normal_force = mass_ * s_.gravity + s_.height_gain * (h_t - body_.height) - s_.height_damping * height_rate_;
    wrench.roll_moment = -s_.attitude_gain * (body_.roll - roll_t) - s_.attitude_damping * roll_rate_;
    wrench.pitch_moment = -s_.attitude_gain * (body_.pitch - pitch_t) - s_.attitude_damping * pitch_rate_;
    distribute_forces(feet_, force_mode_, com_, body_, wrench, s_.distribution, forces_);
    if (!forces_.met) ++n_.distribution_unmet;
  } else {
    // Fewer than three force-controlled feet: the weight shared evenly among those there are.
    int k = 0;
    for (char f : force_mode_) k += f ? 1 : 0;
    for (std::size_t l = 0; l < m.legs.size(); ++l)
      forces_.force[l] = force_mode_[l] ? Eigen::Vector3d(0, 0, mass_ * s_.gravity / std::max(1, k)) : Eigen::Vector3d::Zero();
  }
  for (int l = 0; l < static_cast<int>(m.legs.size()); ++l) leg_demands(l, q_target);

  const double atm = pm.atmosphere;
  for (int j = 0; j < m.joint_count(); ++j) {
    const seam::JointSensors& js = sensors.joint(j);
    std::array<double, seam::kValvesPerJoint> d{};
    const std::optional<double> p_read[2] = {js.flexor_pressure, js.extensor_pressure};
    // The first demand is what the line holds: the slew limit starts from there.
    if (first_)
      for (std::size_t r = 0; r < 2; ++r) demand_[2 * at(j) + r] = p_read[r] ? std::max(0.0, *p_read[r] - atm) : 0.0;
    if (have_q_[at(j)]) {
      const PairModel pair = pair_model(pm, j, q_);
      PairBox box;
      const auto lo = reflex_minimums(pm, j, q_[at(j)]);
      for (std::size_t r = 0; r < 2; ++r) {
        box.lo[r] = s_.reflex ? std::min(lo[r], s_.max_gauge) : 0.0;
        box.hi[r] = s_.max_gauge;
      }
      const PairAllocation a = allocate_pair(pair, torque_[at(j)], stiffness_[at(j)], box, s_.tolerance);
      if (!a.torque_met) ++n_.torque_shortfalls;
      if (!a.stiffness_met) ++n_.stiffness_shortfalls;
      for (std::size_t r = 0; r < 2; ++r) {
        const std::size_t line = 2 * at(j) + r;
        double& demand = demand_[line];
        const double step = std::clamp(a.gauge[r] - demand, -s_.max_demand_step, s_.max_demand_step);
        if (step != a.gauge[r] - demand) ++n_.limited_steps;
        n_.largest_demand_step = std::max(n_.largest_demand_step, std::abs(step));
        demand += step;
        if (!p_read[r]) continue;  // no reading: this line's valves stay closed
        const auto& pl = pm.lines[line];
        const double p_rate = pressure_rates_.update(static_cast<int>(line), *p_read[r], sensors.time.seconds);
        const LineReading reading{*p_read[r], pneumatics::line_volume(pm, pl, q_.data()), volume_rate(pm, pl, q_.data(), qdot_.data()), p_rate};
        const auto io = loop_.duties(demand + atm, step / dt_, reading);
        d[2 * r] = io[0];
        d[2 * r + 1] = io[1];
      }
    }
    cmd.set_duties(j, d);
    std::copy(d.begin(), d.end(), duties.begin() + static_cast<std::ptrdiff_t>(seam::kValvesPerJoint * at(j)));
  }
  first_ = false;
  ++n_.ticks;
}

}  // namespace blaberus::control
