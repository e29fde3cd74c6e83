#pragma once
// What a walking run records for the seed's chapter 6 metrics and chapter 7 figures: desired
// and actual joint angles and foot positions, the commanded and actual footfalls, the body's
// motion, segment contacts and the air drawn. Built from a run's recorded signals
// (walking_trace_from_signals); walking_metrics.h reads it.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "record/memory_sink.h"
#include "seam/contact_event.h"
#include "seam/plant_layout.h"

namespace blaberus::analysis {

using seam::ContactEvent;

struct WalkingTrace {
  std::vector<std::string> leg_names;    // "RF","RM","RR","LF","LM","LR"
  std::vector<std::string> joint_names;  // "RF.gamma", ... (24)
  std::vector<int> joint_leg;            // leg index of each joint
  std::vector<double> t;                 // [s] samples at the log rate
  std::vector<std::vector<double>> q_des, q;                 // [joint][sample] rad
  std::vector<std::vector<Eigen::Vector3d>> foot_des, foot;  // [leg][sample] BC-joint frame, m
  std::vector<std::vector<char>> stance;                     // [leg][sample] 1 = commanded stance
  std::vector<std::vector<char>> foot_contact;  // [leg][sample] 1 = foot on the ground (may be empty: air walking)
  std::vector<std::vector<double>> foot_load;   // [leg][sample] N, the ground's normal force (empty unless leg.*.load was recorded)
  std::vector<Eigen::Vector3d> body_pos;  // [sample] world position of the body frame's origin (level with the BC joints), m (x forward, z up from the ground)
  std::vector<Eigen::Vector3d> body_rpy;  // [sample] roll, pitch, yaw, rad
  std::vector<ContactEvent> contacts;
  std::vector<double> stance_speed;  // [sample] m/s the gait moves its stance feet (empty: not recorded)
  // [leg][sample][point] height above the ground of coxa I's end, the CF and the FT joint [m]
  // (analysis/clearance.h); empty: not computed (no ground under the robot).
  std::vector<std::vector<std::array<double, 3>>> clearance;
  double standing_height = 0;      // body origin's height above the ground when the feet just touch [m]
  double body_height = 0;          // the body's own vertical thickness [m] (the seed's "body height" for bounce %)
  double air_used_std_litres = 0;  // standard litres drawn from the supply
  double sim_seconds = 0, cpu_seconds = 0;  // for the real-time factor
  double cycle_period = 0;  // [s] gait cycle for whole-cycle averaging (0: use the whole window)
  double settle = 0;        // [s] metrics ignore samples before this
};

// The body's orientation from a body_rpy sample (yaw, then pitch, then roll: z-y-x).
Eigen::Matrix3d body_rotation(const Eigen::Vector3d& rpy);

// The signals of the README's scheme (record/signal_scheme.h) as a trace: joint angles and
// targets, foot targets and positions, stance, and when recorded foot contact and the body's
// pose. Without body.* signals the body is taken as held at the origin (a plant without a world,
// like the kinematic one); `with_contact` reads leg.*.contact into foot_contact. The columns are
// moved out of `memory` (a long run holds them once). Throws RunError naming a signal the run did
// not record. The scalar fields (heights, air, times) are the caller's to set.
WalkingTrace walking_trace_from_signals(record::MemorySink& memory, const seam::PlantLayout& layout, bool with_contact);

}  // namespace blaberus::analysis
