#pragma once
// What a walking run records for the seed's chapter 6 metrics and chapter 7 figures: desired
// and actual joint angles and foot positions, the commanded and actual footfalls, the body's
// motion, segment contacts and the air drawn. A dynamics run fills it; walking_metrics.h reads it.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace blaberus::tasks {

// A segment other than the foot touching the ground (or leaving it: start = false).
struct ContactEvent {
  double t = 0;      // [s]
  int leg = -1;      // index into WalkingTrace::leg_names; -1 for the body
  std::string part;  // "coxa_I", "coxa_II", "femur", "tibia", "body"
  bool start = true;
};

struct WalkingTrace {
  std::vector<std::string> leg_names;    // "RF","RM","RR","LF","LM","LR"
  std::vector<std::string> joint_names;  // "RF.gamma", ... (24)
  std::vector<int> joint_leg;            // leg index of each joint
  std::vector<double> t;                 // [s] samples at the log rate
  std::vector<std::vector<double>> q_des, q;                 // [joint][sample] rad
  std::vector<std::vector<Eigen::Vector3d>> foot_des, foot;  // [leg][sample] BC-joint frame, m
  std::vector<std::vector<char>> stance;                     // [leg][sample] 1 = commanded stance
  std::vector<std::vector<char>> foot_contact;  // [leg][sample] 1 = foot on the ground (may be empty: air walking)
  std::vector<Eigen::Vector3d> body_pos;  // [sample] world position of the body's centre of mass, m (x forward, z up from the ground)
  std::vector<Eigen::Vector3d> body_rpy;  // [sample] roll, pitch, yaw, rad
  std::vector<ContactEvent> contacts;
  double standing_height = 0;      // body COM height above the ground when standing [m]
  double body_height = 0;          // the body's own vertical thickness [m] (the seed's "body height" for bounce %)
  double air_used_std_litres = 0;  // standard litres drawn from the supply
  double sim_seconds = 0, cpu_seconds = 0;  // for the real-time factor
  double cycle_period = 0;  // [s] gait cycle for whole-cycle averaging (0: use the whole window)
  double settle = 0;        // [s] metrics ignore samples before this
};

}  // namespace blaberus::tasks
