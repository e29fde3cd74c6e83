#pragma once
// The Bullet plant: the robot as a btMultiBody (sim/bullet_world.h) driven by its air muscles.
// It accepts valve duties (the pneumatic state is integrated in substeps inside every physics
// step and its torques re-applied every step) and, for tests and studies, joint torques.
//
// One base tick is one physics step, so a control period is a whole number of physics steps and
// simulated time is never dropped. Ground truth (body pose, contacts, air used) is read from the
// plant directly, never through Sensors.
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/model.h"
#include "pneumatics/system.h"
#include "seam/contact_event.h"
#include "seam/plant.h"
#include "sim/bullet_world.h"

namespace blaberus::sim {

enum class BodyMode {
  Free,       // ground and standing
  Held,       // air walking: the body is fixed in space
  Supported,  // a constant upward force carries a fraction of the weight
};

struct DivergenceLimits {
  double max_joint_velocity = 60;  // [rad/s]
  double max_kinetic_energy = 200; // [J]
};

struct BulletPlantOptions {
  BulletWorldOptions world;
  BodyMode mode = BodyMode::Free;
  double support_fraction = 0;     // Supported: share of m g the support carries
  double joint_damping = 0.4;      // viscous joint friction [N m s/rad], applied by the world (BulletWorldOptions)
  pneumatics::PneumaticOptions pneumatic;
  std::vector<double> initial_q;                     // joint angles at reset [rad]
  Eigen::Isometry3d initial_body = Eigen::Isometry3d::Identity();
  std::vector<double> initial_gauge;                 // per pressure line [Pa, gauge]; empty: atmospheric
  DivergenceLimits limits;
  // A sensor model applied to every reading (quantisation, noise, lag); dt since the last read.
  std::function<void(seam::Sensors&, double dt)> sensor_filter;
  std::function<void()> sensor_reset;
};

class BulletPlant : public seam::Plant {
 public:
  // What it accepts (valve duties and torques; only torques without pneumatics) and measures
  // (angles, both line pressures with pneumatics; foot contact and load), without a plant. No
  // joint rates: Robot V has no velocity sensors, so a controller run on this plant must estimate
  // them as on the robot; the true rates are ground truth (joint_rates(), for the recorder).
  static seam::PlantInterfaces declaration(seam::PlantLayout layout, bool pneumatics);

  // `pm` may be null: then the plant accepts only torques. `ground` shapes are owned by the caller.
  BulletPlant(const model::Model& model, const pneumatics::PneumaticModel* pm, const RobotDynamics& rd, BulletPlantOptions options,
              const std::vector<GroundPiece>& ground, seam::Clock clock);
  ~BulletPlant() override;

  // A new initial state (joint angles, body pose, line pressures), then reset() to it.
  void restart_from(std::vector<double> q, const Eigen::Isometry3d& body, std::vector<double> gauge);

  // Ground truth, for the recorder and the metrics.
  const BulletWorld& world() const { return *world_; }
  const pneumatics::PneumaticState* pneumatic_state() const { return pm_ ? &ps_ : nullptr; }
  const std::vector<seam::ContactEvent>& contact_events() const { return events_; }
  double air_used_kg() const { return air_used_; }
  std::span<const double> joint_torques() const { return tau_; }  // last step's drive (muscles or commanded), without the joint damping [N m]
  std::span<const double> joint_angles() const { return q_; }   // true angles [rad], before any sensor model
  std::span<const double> joint_rates() const { return qdot_; }  // true rates [rad/s]
  const std::vector<char>& feet_touching() const;
  const std::vector<double>& foot_normal_forces() const;  // [N] per leg

 protected:
  void do_read(seam::Sensors& out) override;
  void do_write(const seam::Commands& cmd) override;
  seam::Ticks do_advance(seam::Ticks n) override;
  void do_safe_state(seam::SafeStateMode mode) override;
  void do_reset() override;

 private:
  bool check_divergence(seam::Ticks at);
  void track_contacts(double t);

  const pneumatics::PneumaticModel* pm_;
  BulletPlantOptions o_;
  std::unique_ptr<BulletWorld> world_;
  pneumatics::PneumaticState ps_;
  std::vector<double> q_, qdot_, tau_, tau_pneu_, torque_cmd_, duties_;
  std::vector<char> torque_mode_;
  std::vector<char> part_on_, part_now_;  // per link + 1 (index 0: the body): last step, this step
  std::vector<seam::ContactEvent> events_;
  double air_used_ = 0;
  double last_read_ = 0;
  std::vector<Eigen::Vector3d> com_prev_;
  Eigen::Vector3d body_prev_ = Eigen::Vector3d::Zero();
};

// Standard litres (ANR: 20 degC, 1 atm) of an air mass.
double standard_litres(double kg);

}  // namespace blaberus::sim
