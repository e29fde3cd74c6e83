#pragma once
// The names every run records its signals under, in one place (the README's signal table): the
// recorder, the analysis that reads a run back and `blaberus render RUN` / `plot` all use these.
//
//   joint.<LEG>.<joint>.<q | q_des>          [rad] measured angle, target angle
//   joint.<LEG>.<joint>.<q_true | velocity>  [rad], [rad/s] Bullet's true angle and rate (ground
//                                            truth for metrics; the controller reads neither)
//   line.<LEG>.<joint>.<flexor|extensor>.p_gauge  [Pa] line pressure above atmospheric
//   leg.<LEG>.<target|foot>.<x|y|z>          [m] foot target, FK of the measured angles (BC frame)
//   leg.<LEG>.<stance | contact | pep_target> commanded stance, foot on the ground, PEP target x [m]
//   body.<x|y|z|roll|pitch|yaw>              [m], [rad] the body's pose in the world
//   gait.stance_speed [m/s], air_used [L, at standard conditions]
#include <array>
#include <string>
#include <string_view>

namespace blaberus::record {

inline std::string joint_signal(std::string_view joint, std::string_view quantity) {  // joint "RF.alpha"
  return "joint." + std::string(joint) + "." + std::string(quantity);
}
inline std::string line_signal(std::string_view line, std::string_view quantity) {  // line "RF.alpha.flexor"
  return "line." + std::string(line) + "." + std::string(quantity);
}
inline std::string leg_signal(std::string_view leg, std::string_view quantity) {  // leg "RF"
  return "leg." + std::string(leg) + "." + std::string(quantity);
}
inline constexpr std::array<const char*, 6> kBodySignals{"body.x", "body.y", "body.z", "body.roll", "body.pitch", "body.yaw"};
inline constexpr const char* kStanceSpeedSignal = "gait.stance_speed";
inline constexpr const char* kAirUsedSignal = "air_used";

}  // namespace blaberus::record
