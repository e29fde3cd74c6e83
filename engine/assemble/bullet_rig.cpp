#include "assemble/bullet_rig.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "assemble/control_period.h"
#include "assemble/scenario_pneumatics.h"
#include "assemble/scenario_sensors.h"
#include "assemble/start_precharge.h"
#include "common/atomic_file.h"
#include "common/errors.h"
#include "record/signal_scheme.h"
#include "pneumatics/torque_capacity.h"
#include "sim/static_balance.h"

namespace blaberus::assemble {

sim::BulletWorldOptions bullet_world_options(const dsl::DynamicsConfig& d) {
  sim::BulletWorldOptions o;
  o.gravity = d.gravity.si;
  o.linear_damping = d.bullet.linear_damping;
  o.angular_damping = d.bullet.angular_damping;
  o.max_applied_impulse = d.bullet.max_applied_impulse.si;
  o.max_coordinate_velocity = d.bullet.max_coordinate_velocity.si;
  o.solver_iterations = d.bullet.solver_iterations;
  o.joint_limits = d.joint_limits;
  o.foot_radius = d.feet.active().radius.si;
  o.foot_friction = d.feet.active().friction;
  if (d.ground.model == dsl::GroundModelKind::SpringDamper) {
    const sim::SeedGround g = sim::seed_ground(d.ground, d.feet.active().friction);
    o.foot_stiffness = g.stiffness;
    o.foot_damping = g.damping;
    o.foot_friction = g.friction;
    o.friction_cone = true;
  }
  o.segment_radius = d.segment_radius.si;
  o.segment_friction = d.segment_friction;
  return o;
}

namespace {

sim::BodyMode body_mode(dsl::WalkingMode m) {
  switch (m) {
    case dsl::WalkingMode::Air: return sim::BodyMode::Held;
    case dsl::WalkingMode::Supported: return sim::BodyMode::Supported;
    default: return sim::BodyMode::Free;
  }
}

Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& R) {
  // Z-Y-X (yaw, pitch, roll) angles of the body.
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace

BulletRig::BulletRig(sim::RobotDynamics d, const pneumatics::PneumaticModel* pm, sim::Terrain t)
    : dynamics(std::move(d)), pneumatics(pm), terrain(std::move(t)) {}

void BulletRig::add_signals(record::SignalRegistry& registry, int d) {
  // Ground truth for the metrics and plots only: the controller sees joint.<J>.q (the sensor
  // model's reading) and no velocity at all.
  for (int j = 0; j < bullet->layout().joint_count(); ++j) {
    const std::string& jn = bullet->layout().joint_name(j);
    q_true_.push_back(registry.add(record::joint_signal(jn, "q_true"), "rad", d, "true joint angle (before the sensor model)"));
    qdot_true_.push_back(registry.add(record::joint_signal(jn, "velocity"), "rad/s", d, "true joint rate (Robot V measures none)"));
  }
  if (pneumatics)
    for (const auto& line : pneumatics->lines) line_p_.push_back(registry.add(record::line_signal(line.name, "p_gauge"), "Pa", d));
  for (const auto& leg : bullet->layout().legs) contact_.push_back(registry.add(record::leg_signal(leg.name, "contact"), "1", d));
  for (const auto& leg : bullet->layout().legs)
    load_.push_back(registry.add(record::leg_signal(leg.name, "load"), "N", d, "the ground's force on the foot along the surface normal (ground truth)"));
  for (std::size_t i = 0; i < body_.size(); ++i) body_[i] = registry.add(record::kBodySignals[i], i < 3 ? "m" : "rad", d);
  air_ = registry.add(record::kAirUsedSignal, "L", d,
                      "air drawn from the supply since the start, in litres at standard conditions (ANR: 20 degC, 100 kPa, 65 % RH; 1.2041 kg/m^3)");
}

void BulletRig::set_signals(record::SignalRegistry& registry) const {
  const auto q = bullet->joint_angles(), qdot = bullet->joint_rates();
  for (std::size_t j = 0; j < q_true_.size(); ++j) {
    registry.set(q_true_[j], q[j]);
    registry.set(qdot_true_[j], qdot[j]);
  }
  const auto pose = bullet->world().body_pose();
  const Eigen::Vector3d p = pose.translation(), rpy = roll_pitch_yaw(pose.linear());
  for (int i = 0; i < 3; ++i) {
    registry.set(body_[static_cast<std::size_t>(i)], p(i));
    registry.set(body_[static_cast<std::size_t>(i + 3)], rpy(i));
  }
  const auto& touching = bullet->feet_touching();
  for (std::size_t l = 0; l < contact_.size(); ++l) registry.set(contact_[l], touching[l] ? 1.0 : 0.0);
  const auto& loads = bullet->foot_normal_forces();
  for (std::size_t l = 0; l < load_.size(); ++l) registry.set(load_[l], loads[l]);
  if (const auto* ps = bullet->pneumatic_state())
    for (std::size_t l = 0; l < line_p_.size(); ++l) registry.set(line_p_[l], ps->lines[l].pressure - pneumatics->atmosphere);
  registry.set(air_, sim::standard_litres(bullet->air_used_kg()));
  if (bullet->clock().seconds(bullet->now()) >= settle) {
    double total = 0;
    for (const double t : bullet->joint_torques()) total += std::abs(t);
    torque_abs_sum_ += total;
    ++torque_samples_;
  }
}

double BulletRig::air_used_std_litres() const { return sim::standard_litres(bullet->air_used_kg()); }

void BulletRig::add_metrics(nlohmann::json& metrics) const {
  nlohmann::json pre = nlohmann::json::array();
  const auto& layout = bullet->layout();
  for (std::size_t j = 0; j < precharge.torque_error.size(); ++j)
    pre.push_back({{"joint", layout.joint_name(static_cast<int>(j))}, {"torque", load.torque.empty() ? 0.0 : load.torque[j]},
                   {"missed_by", precharge.torque_error[j]}});
  metrics["precharge"] = pre;
  metrics["terrain"] = terrain.describe();
  metrics["balance"] = balance;
  // Seed 9.5.3 (figure 109): the settled robot's joint torques summed, against the inverse statics'.
  nlohmann::json jt = {{"what", "sum over the joints of |applied joint torque| (muscles minus joint friction), mean over the logged samples after settle"},
                       {"samples", torque_samples_}};
  jt["simulation_mean_total_abs_Nm"] = torque_samples_ > 0 ? nlohmann::json(torque_abs_sum_ / static_cast<double>(torque_samples_)) : nlohmann::json(nullptr);
  metrics["joint_torque"] = jt;
}


void BulletRig::write_files(const record::RunFolder& run) const {
  nlohmann::json links = nlohmann::json::array();
  for (const auto& l : dynamics.links) {
    links.push_back({{"joint", l.name}, {"segment", l.segment}, {"mass_kg", l.mass}, {"com_m", {l.com.x(), l.com.y(), l.com.z()}},
                     {"principal_inertia_kg_m2", {l.inertia.x(), l.inertia.y(), l.inertia.z()}}, {"inertia_assumed", l.inertia_assumed}});
    if (l.has_tarsus) links.back()["tarsus"] = {{"mass_kg", l.tarsus_mass}, {"foot_m", {l.tip.x(), l.tip.y(), l.tip.z()}}};
  }
  const auto& b = balance;
  nlohmann::json out{{"body_mass_kg", dynamics.body_mass},
                     {"body_com_m", {dynamics.body_com.x(), dynamics.body_com.y(), dynamics.body_com.z()}},
                     {"total_mass_kg", dynamics.total_mass()}};
  if (b.contains("robot_com_body_in")) {
    out["robot_com_at_start_pose_in"] = b["robot_com_body_in"];
    out["tripod_stability_margins"] = b["tripod_stability_margins"];
  }
  out["links"] = links;
  write_file_atomic(run.file("dynamics.json"), out.dump(2) + "\n");
}

seam::Ticks control_ticks(const dsl::LoadedScenario& loaded) {
  const auto& s = loaded.scenario;
  return control_period_ticks(loaded, "gait.control_rate", s.gait.control_rate.si, "dynamics.physics_step", s.dynamics.physics_step.si,
                              "e.g. control 1 kHz with dynamics.physics_step 1 ms or 0.5 ms");
}

void validate_bullet_rig(const dsl::LoadedScenario& loaded, const model::Model& model) {
  (void)control_ticks(loaded);
  (void)sim::robot_dynamics(model, &loaded.sources);
  (void)scenario_pneumatics(loaded, model, false);
  if (dsl::sensors_enabled(loaded.scenario)) (void)robot_calibration(loaded, model);
  const auto& d = loaded.scenario.dynamics;
  sim::validate_ground_model(d.ground, d.feet.active().friction, dsl::source_of(loaded, "dynamics.ground"));
  (void)sim::Terrain::from_config(d.terrain, dsl::path_from_key(loaded, "dynamics.terrain.file", ".").parent_path(),
                                  dsl::source_of(loaded, "dynamics.terrain"));
}

std::unique_ptr<BulletRig> make_bullet_rig(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel* pm) {
  const auto& s = loaded.scenario;
  const auto& d = s.dynamics;
  auto rig = std::make_unique<BulletRig>(
      sim::robot_dynamics(model, &loaded.sources), pm,
      sim::Terrain::from_config(d.terrain, dsl::path_from_key(loaded, "dynamics.terrain.file", ".").parent_path(), dsl::source_of(loaded, "dynamics.terrain")));
  BulletRig* r = rig.get();
  r->mode = s.walking.mode;
  r->settle = s.walking.settle.si;
  sim::BulletPlantOptions o;
  o.world = bullet_world_options(d);
  o.mode = body_mode(s.walking.mode);
  o.support_fraction = s.walking.mode == dsl::WalkingMode::Supported ? s.walking.support_fraction : 0.0;
  o.joint_damping = d.joint_damping.si;
  o.pneumatic = scenario_pneumatic_options(s);
  o.limits = {d.divergence.max_joint_velocity.si, d.divergence.max_kinetic_energy.si};
  r->sensors = scenario_sensor_model(loaded, model, pm, true);
  if (r->sensors) {
    o.sensor_filter = [r](seam::Sensors& sensors, double dt) { r->sensors->apply(sensors, dt); };
    o.sensor_reset = [r] { r->sensors->reset(); };
  }
  for (const auto& p : r->terrain.bullet_pieces()) {
    sim::GroundPiece g;
    g.shape = p.shape;
    const btVector3 t = p.transform.getOrigin();
    const btQuaternion q = p.transform.getRotation();
    g.pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
    g.pose.translation() = Eigen::Vector3d(t.x(), t.y(), t.z());
    r->ground.push_back(g);
  }
  r->bullet = std::make_unique<sim::BulletPlant>(model, pm, r->dynamics, std::move(o), r->ground,
                                                seam::Clock::from_period(d.physics_step.si));
  return rig;
}

namespace {

// The whole robot's centre of mass at the start pose (body level), both tripods' stability margins
// and the inverse statics of the whole weight on all six feet, body frame, inches.
// Seed 10.4, are the actuators strong enough: per joint, the torque standing on six feet needs at
// the start pose against the most its pair gives at the supply pressure, there and at the
// weakest angle of its ROM.
nlohmann::json actuator_capacity(const pneumatics::PneumaticModel& pm, const std::vector<double>& q0, const std::vector<double>& needed) {
  const auto cap = pneumatics::torque_capacity(pm, q0);
  nlohmann::json joints = nlohmann::json::array();
  int short_at_pose = 0, short_over_rom = 0;
  std::string worst;
  double worst_use = 0;
  for (std::size_t j = 0; j < cap.size() && j < needed.size(); ++j) {
    const auto& c = cap[j];
    const double use = pneumatics::capacity_use(needed[j], c.toward_positive, c.toward_negative);
    const double use_rom = pneumatics::capacity_use(needed[j], c.weakest_positive, c.weakest_negative);
    short_at_pose += use > 1;
    short_over_rom += use_rom > 1;
    if (use > worst_use) worst_use = use, worst = pm.joints[j].name;
    joints.push_back({{"joint", pm.joints[j].name}, {"needed_Nm", needed[j]},
                      {"capacity_Nm", needed[j] >= 0 ? c.toward_positive : c.toward_negative},
                      {"weakest_over_rom_Nm", needed[j] >= 0 ? c.weakest_positive : c.weakest_negative},
                      {"use", std::isfinite(use) ? nlohmann::json(use) : nlohmann::json(nullptr)},
                      {"use_at_weakest", std::isfinite(use_rom) ? nlohmann::json(use_rom) : nlohmann::json(nullptr)}});
  }
  return {{"what", "standing torque on six feet (inverse statics, start pose) against one line at the supply pressure and the other vented (eq. 44)"},
          {"joints", joints}, {"short_at_pose", short_at_pose}, {"short_at_weakest_angle", short_over_rom},
          {"worst_joint", worst}, {"worst_use", worst_use}};
}

nlohmann::json start_balance(const model::Model& model, const sim::RobotDynamics& rd, const std::vector<double>& q0,
                             const std::vector<Eigen::Vector3d>& feet, double gravity, const pneumatics::PneumaticModel* pm) {
  constexpr double kIn = 0.0254;
  nlohmann::json b = nlohmann::json::object();
  const Eigen::Vector3d com = sim::robot_com(model, rd, q0);
  b["pose"] = "the start pose, body level";
  b["robot_com_body_in"] = {com.x() / kIn, com.y() / kIn, com.z() / kIn};
  b["body_com_body_in"] = {rd.body_com.x() / kIn, rd.body_com.y() / kIn, rd.body_com.z() / kIn};
  double rear_x = 0;
  int rear = 0;
  for (const auto& leg : model.legs)
    if (leg.type == "rear") rear_x += leg.attachment.x(), ++rear;
  if (rear > 0) b["com_ahead_of_rear_bc_in"] = (com.x() - rear_x / rear) / kIn;
  nlohmann::json margins = nlohmann::json::array();
  for (const auto& m : sim::tripod_margins(model, rd, q0)) margins.push_back({{"legs", m.legs}, {"margin_in", m.margin / kIn}});
  b["tripod_stability_margins"] = margins;
  // Standing on all six feet: the margin of the centre of mass over their polygon (seed 9.5.3:
  // gamma turned inward moves the feet in and "reduces the stability").
  std::vector<Eigen::Vector2d> support;
  for (const auto& f : feet) support.push_back(f.head<2>());
  b["support_margin_in"] = sim::support_margin(support, com.head<2>()) / kIn;
  const auto standing = sim::static_load(model, rd, q0, std::vector<char>(model.legs.size(), 1), 1.0, gravity);
  double total = 0;
  for (const double t : standing.torque) total += std::abs(t);
  b["standing_torque_total_abs_Nm"] = total;  // seed figure 109's total joint torque, by the inverse statics
  nlohmann::json is = {{"foot_force_N", standing.foot_force}, {"feet_body_m", nlohmann::json::array()}};
  for (const auto& f : feet) is["feet_body_m"].push_back({f.x(), f.y(), f.z()});
  b["inverse_statics"] = is;
  if (pm) b["actuator_capacity"] = actuator_capacity(*pm, q0, standing.torque);
  return b;
}

}  // namespace

void place_rig(BulletRig& rig, const dsl::LoadedScenario& loaded, const model::Model& model, const std::vector<double>& q0, bool precharge) {
  const auto& s = loaded.scenario;
  const auto& w = s.walking;
  const double radius = s.dynamics.feet.active().radius.si;
  const std::vector<Eigen::Vector3d> feet = sim::feet_in_body(model, q0);
  double reach = 0;
  for (const auto& leg : model.legs)
    reach = std::max(reach, leg.attachment.norm() + leg.l1.norm() + leg.l2.norm() + leg.l3.norm() + leg.l4.norm() + leg.l5.norm());
  // The height at which the lowest foot (over the terrain under it) just touches.
  double touch = -1e9;
  for (const auto& f : feet) touch = std::max(touch, rig.terrain.height(f.x(), f.y()) - f.z() + radius);
  rig.ground_height = touch;
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  const bool air = w.mode == dsl::WalkingMode::Air;
  double top = rig.terrain.height(0, 0);
  for (double x = -1.0; x <= 1.0; x += 0.05)
    for (double y = -1.0; y <= 1.0; y += 0.05) top = std::max(top, rig.terrain.height(x, y));
  body.translation().z() = air ? top + reach + w.air_clearance.si : w.initial.body_height ? w.initial.body_height->si : touch + w.initial.drop.si;

  std::vector<double> gauge;
  if (rig.pneumatics && precharge) {
    auto start = start_precharge(loaded, model, rig.dynamics, *rig.pneumatics, q0);
    rig.load = std::move(start.load);
    rig.precharge = std::move(start.precharge);
    gauge = std::move(start.gauge);
  }
  rig.balance = start_balance(model, rig.dynamics, q0, feet, s.dynamics.gravity.si, rig.pneumatics);
  rig.bullet->restart_from(q0, body, gauge);
}

namespace {

PlantDeclaration declare_bullet(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const bool pneumatics = loaded.scenario.robot.pneumatics.has_value();
  return {sim::BulletPlant::declaration(seam::layout_of(model), pneumatics), seam::Clock::from_period(loaded.scenario.dynamics.physics_step.si),
          control_ticks(loaded), pneumatics, true};
}

std::unique_ptr<PlantRig> open_bullet(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel* pm,
                                      const std::vector<double>& q0) {
  auto rig = make_bullet_rig(loaded, model, pm);
  place_rig(*rig, loaded, model, q0);
  return rig;
}

}  // namespace

Backend bullet_backend() { return {dsl::BackendKind::Bullet, validate_bullet_rig, declare_bullet, open_bullet}; }

}  // namespace blaberus::assemble
