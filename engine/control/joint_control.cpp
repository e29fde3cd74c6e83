#include "control/joint_control.h"

#include <algorithm>
#include <cmath>

namespace blaberus::control {

ControllerSettings make_controller(const dsl::JointControlConfig& cfg, bool tensioning_reflex, const pneumatics::PneumaticModel& pm,
                                   const dsl::SourceMap* sources) {
  ControllerSettings c;
  c.kind = cfg.kind;
  c.deadband = cfg.deadband;
  c.reflex_gain = cfg.reflex_gain;
  c.reflex = tensioning_reflex;
  c.velocity_cutoff = cfg.velocity_filter.si;
  const Gains common{cfg.gains.kp.si, cfg.gains.kd.si, cfg.gains.k_torque.si};
  c.gains.assign(pm.joints.size(), common);
  std::vector<Diagnostic> diags;
  for (const auto& entry : cfg.joint_gains) {
    const std::string& name = entry.first;
    const auto& g = entry.second;
    auto it = std::find_if(pm.joints.begin(), pm.joints.end(), [&](const auto& j) { return j.name == name; });
    const std::string key = "joint_control.joint_gains." + name;
    if (it == pm.joints.end()) {
      SourceLoc loc;
      if (sources)
        if (auto s = sources->find(key); s != sources->end()) loc = s->second;
      diags.push_back({loc, key, "no joint named '" + name + "'", "joints are named leg.joint, e.g. RF.cf"});
      continue;
    }
    c.gains[static_cast<std::size_t>(it - pm.joints.begin())] = {g.kp.si, g.kd.si, g.k_torque.si};
  }
  if (!diags.empty()) throw InputError(std::move(diags));
  return c;
}

double joint_demand(dsl::JointControlKind kind, const Gains& g, const JointDemand& d, const JointFeedback& f) {
  switch (kind) {
    case dsl::JointControlKind::P: return g.kp * (d.angle - f.q);
    case dsl::JointControlKind::PD: return g.kp * (d.angle - f.q) - g.kd * f.qdot;
    case dsl::JointControlKind::Torque: return g.k_torque * (d.torque - f.torque);
    case dsl::JointControlKind::StanceForce: return 0.0;  // control/stance_control.h drives its joints through pressure demands
  }
  return 0.0;
}

std::array<double, 4> joint_duties(double u, double flexion, double deadband) {
  const double v = u * flexion;
  double d = std::min(1.0, std::abs(v));
  if (d < deadband || !std::isfinite(v)) d = 0.0;
  if (v > 0) return {d, 0.0, 0.0, d};
  return {0.0, d, d, 0.0};
}

std::array<double, 2> reflex_minimums(const pneumatics::PneumaticModel& pm, int joint, std::optional<double> q) {
  const auto& flexor = pm.lines[static_cast<std::size_t>(2 * joint)];
  const auto& extensor = pm.lines[static_cast<std::size_t>(2 * joint + 1)];
  if (!q) return {flexor.reflex_pressure_gauge, extensor.reflex_pressure_gauge};
  return {flexor.reflex_pressure_at(*q), extensor.reflex_pressure_at(*q)};
}

void apply_reflex(std::array<double, 4>& duties, const double p_gauge[2], const double p_min[2], double gain) {
  for (int role = 0; role < 2; ++role) {
    if (p_min[role] <= 0.0 || p_gauge[role] >= p_min[role]) continue;
    auto& in = duties[static_cast<std::size_t>(2 * role)];
    auto& out = duties[static_cast<std::size_t>(2 * role + 1)];
    out = 0.0;
    // Added to the joint controller's demand on that line (seed 8.5.3), not a floor under it.
    in = std::min(1.0, in + gain * (p_min[role] - p_gauge[role]) / p_min[role]);
  }
}

void compute_duties(const pneumatics::PneumaticModel& pm, const ControllerSettings& c, std::span<const JointDemand> demand,
                    std::span<const JointFeedback> feedback, std::span<double> duties) {
  for (std::size_t j = 0; j < pm.joints.size(); ++j) {
    const double u = joint_demand(c.kind, c.gains[j], demand[j], feedback[j]);
    auto d = joint_duties(u, pm.joints[j].flexion, c.deadband);
    if (c.reflex) {
      const auto p_min = reflex_minimums(pm, static_cast<int>(j), feedback[j].q);
      apply_reflex(d, feedback[j].p_gauge, p_min.data(), c.reflex_gain);
    }
    std::copy(d.begin(), d.end(), duties.begin() + static_cast<std::ptrdiff_t>(4 * j));
  }
}

void feedback_from_sensors(const seam::Sensors& sensors, const pneumatics::PneumaticModel& pm, VelocityEstimator& rates,
                           std::span<JointFeedback> feedback) {
  for (std::size_t j = 0; j < feedback.size(); ++j) {
    const int jj = static_cast<int>(j);
    const auto& js = sensors.joint(jj);
    auto& f = feedback[j];
    f.q = js.angle.value_or(0.0);
    f.qdot = js.angle ? rates.update(jj, *js.angle, sensors.time.seconds) : rates.estimate(jj);
    f.torque = 0.0;
    f.p_gauge[0] = js.flexor_pressure ? *js.flexor_pressure - pm.atmosphere : 0.0;
    f.p_gauge[1] = js.extensor_pressure ? *js.extensor_pressure - pm.atmosphere : 0.0;
  }
}

seam::ControllerNeeds joint_control_needs(const ControllerSettings& c, const seam::PlantLayout& layout) {
  seam::JointSensorSet reads = seam::JointSensor::Angle;
  if (c.reflex) reads = reads | seam::kLinePressures;
  return seam::ControllerNeeds::uniform("joint control", layout, seam::CommandInterface::ValveDuty, reads);
}

}  // namespace blaberus::control
