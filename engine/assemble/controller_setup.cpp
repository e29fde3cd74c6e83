#include "assemble/controller_setup.h"

#include <map>

#include "assemble/ik_setup.h"
#include "assemble/initial_pose.h"
#include "assemble/scenario_puppet.h"
#include "common/errors.h"
#include "control/joint_control.h"
#include "model/pose.h"

namespace blaberus::assemble {

std::vector<double> initial_pose(const dsl::LoadedScenario& loaded, const model::Model& model) {
  const auto& init = loaded.scenario.walking.initial;
  const std::string& file = init.pose;
  if (file.empty()) {
    if (!init.offsets.empty())
      throw InputError(dsl::source_of(loaded, "walking.initial.offsets"), "walking.initial.offsets", "offsets are added to a pose file",
                       "name one: initial: {pose: poses/standing.yaml}");
    return {};
  }
  std::vector<double> q = model::load_pose(model, dsl::path_from_key(loaded, "walking.initial.pose", file)).joint_vector();
  if (init.offsets.empty()) return q;
  std::map<std::string, double> offsets;
  for (const auto& [joint, angle] : init.offsets) offsets[joint] = angle.si;
  OffsetProblem problem;
  q = offset_pose(model, std::move(q), offsets, &problem);
  if (!problem.message.empty()) {
    const std::string key = "walking.initial.offsets." + problem.joint;
    bool named = false;  // the joint exists: the angle or the pose is the problem, not the name
    for (const auto& leg : model.legs) named = named || leg.joint_index(problem.joint) >= 0;
    std::string joints;
    for (const auto& j : model.legs.front().joints) joints += (joints.empty() ? "" : ", ") + j;
    throw InputError(dsl::source_of(loaded, key), key, problem.message,
                     named ? "a smaller offset, another pose or a wider ROM set (gait.rom)" : "joints of the front legs: " + joints);
  }
  return q;
}

control::PressureLoopSettings pressure_loop_settings(const dsl::PressureLoopConfig& c, bool minimum_pulse) {
  control::PressureLoopSettings o;
  o.time_constant = c.time_constant.si;
  o.feedback = c.feedback;
  o.band = c.band.si;
  o.deadband = c.deadband.si;
  o.minimum_pulse = minimum_pulse;
  return o;
}

control::StanceControlSettings stance_control_settings(const dsl::Scenario& s) {
  const auto& c = s.stance_control;
  control::StanceControlSettings o;
  // Switching valves (and the robot's) open for at least their closing delay once opened.
  o.loop = pressure_loop_settings(c.pressure_loop, s.backend == dsl::BackendKind::Hardware || s.pneumatics.valve_model == dsl::ValveModelKind::Switching);
  o.swing = {c.swing.kp.si, c.swing.kd.si, c.swing.stiffness.si};
  o.stance = {c.stance.kp.si, c.stance.kd.si, c.stance.stiffness.si};
  o.height_gain = c.posture.height_gain.si;
  o.height_damping = c.posture.height_damping.si;
  o.attitude_gain = c.posture.attitude_gain.si;
  o.attitude_damping = c.posture.attitude_damping.si;
  o.distribution = {.friction = c.distribution.friction, .min_force = c.distribution.min_force.si};
  o.blend = c.switching.blend.si;
  o.max_demand_step = c.switching.max_demand_step.si;
  o.touchdown_height = c.switching.touchdown_height.si;
  o.touchdown_force = c.switching.touchdown_force.si;
  o.max_gauge = c.max_pressure.si;
  o.reflex = s.pneumatics.tensioning_reflex;
  o.velocity_cutoff = s.joint_control.velocity_filter.si;
  o.gravity = s.dynamics.gravity.si;
  return o;
}

control::WalkingControllerSetup walking_controller_setup(const dsl::LoadedScenario& loaded, const model::Model& model, const GaitPlan& plan,
                                                         const pneumatics::PneumaticModel* pneumatics, double control_period,
                                                         const std::vector<double>& pose) {
  const auto& s = loaded.scenario;
  control::WalkingControllerSetup setup;
  setup.model = &model;
  setup.paths = plan.paths;
  setup.pep_ranges = plan.pep_ranges;
  setup.gait = &s.gait;
  setup.initial_phases = initial_phases(s);
  for (const auto& leg : model.legs) setup.solvers.push_back(make_leg_solver(loaded, model, leg, s.ik.method));
  setup.control_dt = control_period;
  if (pneumatics) {
    setup.pneumatics = pneumatics;
    // The seed tuned air and ground gains apart: the ground set whenever the feet can touch it.
    dsl::JointControlConfig jc = s.joint_control;
    if (s.walking.mode != dsl::WalkingMode::Air && jc.ground) {
      jc.gains = jc.ground->gains;
      jc.joint_gains = jc.ground->joint_gains;
    }
    setup.joint_control = control::make_controller(jc, s.pneumatics.tensioning_reflex, *pneumatics, &loaded.sources);
    if (jc.kind == dsl::JointControlKind::StanceForce) setup.stance_control = stance_control_settings(s);
  }
  setup.hold_pose = s.walking.mode == dsl::WalkingMode::Standing;
  if (setup.hold_pose) setup.hold_q = pose;
  setup.puppet = scenario_puppet(loaded, model);  // read and checked before any plant is opened
  return setup;
}

}  // namespace blaberus::assemble
