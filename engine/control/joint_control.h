#pragma once
// Joint control: from a position demand (P as the seed, PD as an option) or a torque demand to
// the four valve duties of a joint, with the tensioning reflex applied on top.
//
// The mapping (documented once): a controller computes a signed demand u per joint,
//   P:      u = kp (q_d - q)
//   PD:     u = kp (q_d - q) - kd qdot,  qdot estimated from the angle readings
//           (control/velocity_estimator.h: a backward difference through a first-order low
//           pass of cutoff joint_control.velocity_filter); no plant's velocity reading is used
//   torque: u = k_torque (tau_d - tau), tau the torque the line pressures give now (eq. 44)
// in the engine convention; s = the joint's flexion sign turns it into "more flexor" (u s > 0)
// or "more extensor". With d = min(1, |u|) (zero inside the deadband):
//   u s > 0: flexor inlet d, extensor outlet d (flexor fills, extensor vents)
//   u s < 0: extensor inlet d, flexor outlet d
// so a line never has inlet and outlet commanded together. The tensioning reflex then looks at
// each line: below its offline minimum pressure at the measured joint angle (PressureLine::
// reflex_pressure_at) its outlet is closed and reflex_gain * (p_min - p) / p_min (gauge
// pressures) is added to its inlet duty: the seed's minimum "added to the actuator pressure".
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "control/velocity_estimator.h"
#include "dsl/pneumatics_config.h"
#include "pneumatics/pneumatic_model.h"
#include "seam/interfaces.h"
#include "seam/sensors.h"

namespace blaberus::control {

struct Gains {
  double kp = 4, kd = 0, k_torque = 0.5;
};

struct JointDemand {
  double angle = 0;   // [rad] (P, PD)
  double torque = 0;  // [N m] (torque)
};

struct JointFeedback {
  double q = 0, qdot = 0;
  double torque = 0;                // current pneumatic torque (torque control)
  double p_gauge[2] = {0, 0};       // flexor, extensor line pressures [Pa, gauge]
};

struct ControllerSettings {
  dsl::JointControlKind kind = dsl::JointControlKind::P;
  std::vector<Gains> gains;  // per joint
  double deadband = 0.02;
  double reflex_gain = 5.0;
  bool reflex = false;
  double velocity_cutoff = 25;  // [Hz] of the rate estimator's low pass
};

// Gains per joint from the scenario (joint_gains by name over the common gains). InputError
// naming joint_control.joint_gains.<name> for a joint the model lacks.
ControllerSettings make_controller(const dsl::JointControlConfig& cfg, bool tensioning_reflex, const pneumatics::PneumaticModel& pm,
                                   const dsl::SourceMap* sources = nullptr);

// Signed demand u of one joint.
double joint_demand(dsl::JointControlKind kind, const Gains& g, const JointDemand& d, const JointFeedback& f);

// The four duties (flexor inlet, flexor outlet, extensor inlet, extensor outlet) of one joint.
std::array<double, 4> joint_duties(double u, double flexion, double deadband);

// The tensioning reflex on one joint's duties.
// Joint j's two offline reflex minimums [Pa gauge] (flexor, extensor) at angle q; without an
// angle reading, the largest over the joint's ROM.
std::array<double, 2> reflex_minimums(const pneumatics::PneumaticModel& pm, int joint, std::optional<double> q);

void apply_reflex(std::array<double, 4>& duties, const double p_gauge[2], const double p_min[2], double gain);

// Every joint: duties in valve_index order (4 per joint).
void compute_duties(const pneumatics::PneumaticModel& pm, const ControllerSettings& c, std::span<const JointDemand> demand,
                    std::span<const JointFeedback> feedback, std::span<double> duties);

// Every joint's feedback from a plant's readings: the angle, its rate from `rates` (fed each
// present angle reading; a plant's velocity reading is ignored, Robot V has none), line pressures
// above atmospheric; an absent angle or pressure counts as 0 (an absent angle keeps the last rate).
// The pneumatic torque is not measured (0): torque control needs a model of it, which these
// controllers do not have.
void feedback_from_sensors(const seam::Sensors& sensors, const pneumatics::PneumaticModel& pm, VelocityEstimator& rates,
                           std::span<JointFeedback> feedback);

// What joint control of every joint needs of a plant: valve duties and angles everywhere (PD's
// rate comes from the angles), both line pressures for the tensioning reflex.
seam::ControllerNeeds joint_control_needs(const ControllerSettings& c, const seam::PlantLayout& layout);

}  // namespace blaberus::control
