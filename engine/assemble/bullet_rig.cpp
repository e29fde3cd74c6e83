#include "tasks/bullet_rig.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "kinematics/forward.h"
#include "tasks/pneumatic_setup.h"
#include "tasks/task.h"

namespace blaberus::tasks {
namespace {

sim::BulletWorldOptions world_options(const dsl::DynamicsConfig& d) {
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
  o.feet_collide = d.ground.model == dsl::GroundModelKind::Bullet;
  o.segment_radius = d.segment_radius.si;
  o.segment_friction = d.segment_friction;
  return o;
}

sim::BodyMode body_mode(dsl::WalkingMode m) {
  switch (m) {
    case dsl::WalkingMode::Air: return sim::BodyMode::Held;
    case dsl::WalkingMode::Supported: return sim::BodyMode::Supported;
    default: return sim::BodyMode::Free;
  }
}


}  // namespace

sim::Ticks control_ticks(const dsl::LoadedScenario& loaded) {
  const auto& s = loaded.scenario;
  const double ratio = 1.0 / (s.gait.control_rate.si * s.dynamics.physics_step.si);
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || std::round(ratio) < 1)
    throw InputError(source_of(loaded, "gait.control_rate"), "gait.control_rate",
                     fmt::format("the control period is not a whole number of physics steps ({})", sim::format_duration(s.dynamics.physics_step.si)),
                     "e.g. control 1 kHz with dynamics.physics_step 1 ms or 0.5 ms");
  return static_cast<sim::Ticks>(std::llround(ratio));
}

void validate_bullet_rig(const dsl::LoadedScenario& loaded, const model::Model& model) {
  (void)control_ticks(loaded);
  (void)sim::robot_dynamics(model, &loaded.sources);
  (void)scenario_pneumatics(loaded, model, false);
  const auto& d = loaded.scenario.dynamics;
  sim::validate_ground_model(d.ground, source_of(loaded, "dynamics.ground"));
  (void)sim::Terrain::from_config(d.terrain, path_from_key(loaded, "dynamics.terrain.file", ".").parent_path(),
                                  source_of(loaded, "dynamics.terrain"));
}

std::unique_ptr<BulletRig> make_bullet_rig(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& s = loaded.scenario;
  const auto& d = s.dynamics;
  auto rig = std::unique_ptr<BulletRig>(new BulletRig{
      sim::robot_dynamics(model, &loaded.sources), scenario_pneumatics(loaded, model, true),
      sim::Terrain::from_config(d.terrain, path_from_key(loaded, "dynamics.terrain.file", ".").parent_path(), source_of(loaded, "dynamics.terrain")),
      nullptr, {}, {}, nullptr, 0.0, {}, {}});
  BulletRig* r = rig.get();
  sim::BulletPlantOptions o;
  o.world = world_options(d);
  o.mode = body_mode(s.walking.mode);
  o.support_fraction = s.walking.mode == dsl::WalkingMode::Supported ? s.walking.support_fraction : 0.0;
  o.joint_damping = d.joint_damping.si;
  o.pneumatic = scenario_pneumatic_options(s);
  o.limits = {d.divergence.max_joint_velocity.si, d.divergence.max_kinetic_energy.si};
  r->foot_state.assign(model.legs.size(), {});
  if (d.ground.model == dsl::GroundModelKind::SpringDamper) {
    const dsl::GroundModelConfig ground = d.ground;
    o.foot_ground = [r, ground](int leg, const Eigen::Vector3d& p, const Eigen::Vector3d& v, bool& touching) {
      const auto f = sim::foot_contact(ground, r->terrain, p, v, r->foot_state[static_cast<std::size_t>(leg)]);
      touching = f.touching;
      return f.force;
    };
  }
  if (d.sensors.enabled) {
    std::vector<std::pair<double, double>> ranges;
    for (const auto& leg : model.legs)
      for (const auto& rom : leg.rom) ranges.emplace_back(rom.min, rom.max);
    r->sensors = std::make_unique<sim::SensorModel>(d.sensors, ranges, r->pneumatics.supply.regulator_absolute * 1.25, s.seed);
    o.sensor_filter = [r](sim::Sensors& sensors, double dt) { r->sensors->apply(sensors, dt); };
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
  r->plant = std::make_unique<sim::BulletPlant>(model, &r->pneumatics, r->dynamics, std::move(o), r->ground,
                                                sim::Clock::from_period(d.physics_step.si));
  return rig;
}

void place_rig(BulletRig& rig, const dsl::LoadedScenario& loaded, const model::Model& model, const std::vector<double>& q0) {
  const auto& s = loaded.scenario;
  const auto& w = s.walking;
  const double radius = s.dynamics.feet.active().radius.si;
  std::vector<Eigen::Vector3d> feet;
  double reach = 0;
  for (const auto& leg : model.legs) {
    std::vector<double> ql(q0.begin() + leg.first_joint, q0.begin() + leg.first_joint + leg.dof());
    feet.push_back(kinematics::forward_kinematics(leg, ql).body_frame[4]);
    reach = std::max(reach, leg.attachment.norm() + leg.l1.norm() + leg.l2.norm() + leg.l3.norm() + leg.l4.norm());
  }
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
  switch (w.initial.precharge) {
    case dsl::PrechargeKind::None: break;
    case dsl::PrechargeKind::Uniform: gauge.assign(static_cast<std::size_t>(rig.pneumatics.line_count()), w.initial.pressure.si); break;
    case dsl::PrechargeKind::InverseStatics: {
      const std::vector<char> on_ground(model.legs.size(), air ? 0 : 1);
      const double share = air ? 0.0 : w.mode == dsl::WalkingMode::Supported ? 1.0 - w.support_fraction : 1.0;
      rig.load = sim::static_load(model, rig.dynamics, q0, on_ground, share, s.dynamics.gravity.si);
      rig.precharge = sim::precharge_pressures(rig.pneumatics, q0, rig.load.torque, w.initial.pressure.si);
      gauge = rig.precharge.gauge;
      break;
    }
  }
  rig.plant->restart_from(q0, body, gauge);
}

}  // namespace blaberus::tasks
