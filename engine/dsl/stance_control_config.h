#pragma once
// The stance_control block: force and stiffness control in stance, position tracking in swing and
// the switch between them, used when joint_control.kind is stance_force (control/stance_control.h).
#include "dsl/archive.h"

namespace blaberus::dsl {

using TorquePerAngle = Q<Dim{2, 1, -2, -1}>;        // N*m/rad
using TorqueTimePerAngle = Q<Dim{2, 1, -1, -1}>;    // N*m*s/rad
using TorqueTimeNone = Q<Dim{2, 1, -1, 0}>;         // N*m*s

struct PhaseGainsConfig {
  TorquePerAngle kp{20};
  TorqueTimePerAngle kd{0.3};
  TorquePerAngle stiffness{5};
  template <class A>
  void visit(A& a) {
    a.field("kp", kp, "torque demanded per radian of angle error from the IK target", {.min = "0 N*m/rad", .max = "1000 N*m/rad"});
    a.field("kd", kd, "torque per rad/s of the estimated joint rate (from the angle readings)", {.min = "0 N*m*s/rad", .max = "100 N*m*s/rad"});
    a.field("stiffness", stiffness, "restoring stiffness demanded of the antagonistic pair (co-contraction)", {.min = "0 N*m/rad", .max = "1000 N*m/rad"});
  }
};

struct PostureConfig {
  Stiffness height_gain{2000};
  Damping height_damping{100};
  TorquePerAngle attitude_gain{150};
  TorqueTimePerAngle attitude_damping{8};
  template <class A>
  void visit(A& a) {
    a.field("height_gain", height_gain, "normal force per metre the body sits below the planned plane", {.min = "0 N/m", .max = "1e6 N/m"});
    a.field("height_damping", height_damping, "normal force per m/s of the estimated height rate", {.min = "0 N*s/m", .max = "1e5 N*s/m"});
    a.field("attitude_gain", attitude_gain, "roll and pitch moment per radian of tilt against the planned plane", {.min = "0 N*m/rad", .max = "1e5 N*m/rad"});
    a.field("attitude_damping", attitude_damping, "moment per rad/s of the estimated roll and pitch rates", {.min = "0 N*m*s/rad", .max = "1e4 N*m*s/rad"});
  }
};

struct DistributionConfig {
  double friction = 0.6;
  Force min_force{2};
  template <class A>
  void visit(A& a) {
    a.field("friction", friction, "friction coefficient of the cones the foot forces are kept in", {.min = "0", .max = "5"});
    a.field("min_force", min_force, "least normal force on every force-controlled stance foot", {.min = "0 N", .max = "1000 N"});
  }
};

struct SwitchConfig {
  Time blend{0.05};
  Pressure max_demand_step{20e3};
  Length touchdown_height{0.3 * 0.0254};
  Force touchdown_force{20};
  template <class A>
  void visit(A& a) {
    a.field("blend", blend, "time over which a leg's torque and stiffness demands blend between swing and stance", {.min = "0 s", .max = "1 s"});
    a.field("max_demand_step", max_demand_step, "largest change of any line's pressure demand in one control period", {.min = "0.1 kPa", .max = "1000 kPa"});
    a.field("touchdown_height", touchdown_height,
            "a leg the gait puts in stance goes to force control when its measured foot is this close to the plane of the other stance feet",
            {.min = "0 in", .max = "5 in"});
    a.field("touchdown_force", touchdown_force,
            "... or when the ground force on the foot that the line pressures' joint torques imply (through the leg's Jacobian) reaches this",
            {.min = "0 N", .max = "1000 N"});
  }
};

struct PressureLoopConfig {
  Time time_constant{0.01};
  double feedback = 0.5;
  Pressure band{20e3};
  Pressure deadband{1.5e3};
  template <class A>
  void visit(A& a) {
    a.field("time_constant", time_constant, "the feed-forward closes a pressure error in this time", {.min = "0.1 ms", .max = "1 s"});
    a.field("feedback", feedback, "duty added per band of pressure error", {.min = "0", .max = "100"});
    a.field("band", band, "pressure error of one feedback unit", {.min = "0.1 kPa", .max = "1000 kPa"});
    a.field("deadband", deadband, "pressure errors below this close both valves", {.min = "0 kPa", .max = "100 kPa"});
  }
};

struct StanceControlConfig {
  PhaseGainsConfig swing;
  PhaseGainsConfig stance{TorquePerAngle{30}, TorqueTimePerAngle{0.5}, TorquePerAngle{15}};
  PostureConfig posture;
  DistributionConfig distribution;
  SwitchConfig switching;
  PressureLoopConfig pressure_loop;
  Pressure max_pressure{0};
  template <class A>
  void visit(A& a) {
    a.field("swing", swing, "swing legs: position tracking through torque and stiffness demands");
    a.field("stance", stance, "stance legs: the same around the IK targets, on top of the foot's share of the weight and posture");
    a.field("posture", posture, "body height, roll and pitch from the plane through the stance feet, against the planned one");
    a.field("distribution", distribution, "how the weight and posture wrench is shared over the stance feet");
    a.field("switch", switching, "swing <-> stance: touch-down from the measured foot height, lift-off from the gait, the blend");
    a.field("pressure_loop", pressure_loop, "the pressure loop of every line");
    a.field("max_pressure", max_pressure, "highest pressure demand, gauge; 0: the supply's", {.min = "0 kPa", .max = "2000 kPa"});
  }
};

}  // namespace blaberus::dsl
