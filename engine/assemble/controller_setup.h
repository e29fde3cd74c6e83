#pragma once
// The one builder of the walking controller's setup from a resolved scenario: foot paths, the
// gait configuration and Cruse phases, an IK solver per leg, the control period, and for plants
// that take valve duties the joint control (the ground gain set whenever the feet can touch the
// ground) with the tensioning reflex; a standing scenario holds its pose file instead of walking,
// and walking.puppet.file (read and checked here, assemble/scenario_puppet.h) replaces the gait.
// The walking task, the gait task and the benchmark all build their controller here.
#include "assemble/gait_plan.h"
#include "control/walking_controller.h"
#include "dsl/scenario.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"

namespace blaberus::assemble {

// `pneumatics`: the robot's compiled pneumatics when the plant takes valve duties, else null
// (position targets only). `control_period`: [s]. `pose`: initial_pose(), what a standing run
// holds. The setup refers to `loaded`, `model` and `pneumatics`, which must outlive the controller.
control::WalkingControllerSetup walking_controller_setup(const dsl::LoadedScenario& loaded, const model::Model& model, const GaitPlan& plan,
                                                         const pneumatics::PneumaticModel* pneumatics, double control_period,
                                                         const std::vector<double>& pose);

// The stance controller's settings from the scenario's stance_control block (and the run's valve
// model, reflex, rate filter and gravity).
control::StanceControlSettings stance_control_settings(const dsl::Scenario& s);

// A pressure loop's settings from a stance_control.pressure_loop block; `minimum_pulse` for
// valves that, once opened, stay open for at least their closing delay (switching valves, the
// robot's). What stance_control_settings and the pressure_step task use.
control::PressureLoopSettings pressure_loop_settings(const dsl::PressureLoopConfig& c, bool minimum_pulse);

// The joint angles of walking.initial.pose (model order); empty when the scenario names none.
std::vector<double> initial_pose(const dsl::LoadedScenario& loaded, const model::Model& model);

}  // namespace blaberus::assemble
