// Walking metrics on synthetic traces whose answers are known in closed form: a body at exactly
// 7.32 in/s bouncing sinusoidally, joint errors of a known offset and sine, a fall at a known
// time, NaN and short traces; and the chapter 7 figures written as real PNGs.
#include <algorithm>
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "common/errors.h"
#include "analysis/clearance.h"
#include "analysis/walking_metrics.h"
#include "kinematics/forward.h"
#include <Eigen/Geometry>
#include "analysis/walking_report.h"
#include "tasks/walking_figures.h"
#include "test_support.h"

namespace blaberus::tasks {
namespace {

using namespace analysis;

namespace fs = std::filesystem;
constexpr double kIn = 0.0254;
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr double kSpeed = 7.32 * kIn;  // [m/s]
constexpr double kPeriod = 1.2;        // [s]
constexpr double kBounceAmp = 0.006;   // [m] so peak-to-peak 0.012 m
constexpr double kStand = 0.2, kBodyHeight = 0.1;
constexpr double kOffset = 0.01;   // [rad] joint 0 error
constexpr double kSineErr = 0.02;  // [rad] joint 1 error amplitude

// Robot V's legs and joints; 100 Hz samples from 0 to `duration`; the body walks at exactly
// 7.32 in/s with a sinusoidal bounce of period kPeriod whose peaks fall on samples.
WalkingTrace synthetic(double duration, double settle = 0.5) {
  WalkingTrace tr;
  tr.leg_names = {"RF", "RM", "RR", "LF", "LM", "LR"};
  const std::vector<std::vector<std::string>> joints = {{"gamma", "beta", "alpha", "cf", "ft"}, {"beta", "alpha", "cf", "ft"}, {"beta", "cf", "ft"}};
  for (int l = 0; l < 6; ++l)
    for (const auto& j : joints[static_cast<std::size_t>(l % 3)]) {
      tr.joint_names.push_back(tr.leg_names[static_cast<std::size_t>(l)] + "." + j);
      tr.joint_leg.push_back(l);
    }
  const int n = static_cast<int>(std::lround(duration * 100)) + 1;
  const std::size_t nj = tr.joint_names.size();
  tr.q_des.assign(nj, {});
  tr.q.assign(nj, {});
  tr.foot_des.assign(6, {});
  tr.foot.assign(6, {});
  tr.stance.assign(6, {});
  tr.foot_contact.assign(6, {});
  for (int i = 0; i < n; ++i) {
    const double t = i / 100.0, w = 2 * kPi * t / kPeriod;
    tr.t.push_back(t);
    for (std::size_t j = 0; j < nj; ++j) {
      const double des = 0.5 * std::sin(w + static_cast<double>(j));
      tr.q_des[j].push_back(des);
      tr.q[j].push_back(des + (j == 0 ? kOffset : j == 1 ? kSineErr * std::sin(w) : 0.0));
    }
    for (std::size_t l = 0; l < 6; ++l) {
      const bool in_stance = std::fmod(t / kPeriod + (l % 2 ? 0.5 : 0.0), 1.0) < 0.5;
      const Eigen::Vector3d des(0.1 + 0.05 * std::cos(w), -0.25, -0.2 + (in_stance ? 0.0 : 0.03 * std::sin(w)));
      tr.foot_des[l].push_back(des);
      tr.foot[l].push_back(des + (l == 0 ? Eigen::Vector3d(0.001, -0.002, 0) : Eigen::Vector3d(0, 0, 0.003 * std::sin(w))));
      tr.stance[l].push_back(in_stance ? 1 : 0);
      tr.foot_contact[l].push_back(in_stance && std::fmod(t / kPeriod, 0.5) > 0.05 ? 1 : 0);
    }
    tr.body_pos.emplace_back(kSpeed * t, 0.01 * std::sin(w), kStand + kBounceAmp * std::sin(w));
    tr.body_rpy.emplace_back(0.02 * std::sin(w), 0.01 * std::cos(w), 0.001 * t);
  }
  tr.standing_height = kStand;
  tr.body_height = kBodyHeight;
  tr.cycle_period = kPeriod;
  tr.settle = settle;
  tr.air_used_std_litres = 3.0;
  tr.sim_seconds = duration;
  tr.cpu_seconds = duration / 2;
  return tr;
}

TEST(WalkingMetrics, SpeedAndBounceOfAKnownBody) {
  const auto m = walking_metrics(synthetic(0.5 + 4 * kPeriod));
  EXPECT_EQ(m["window"]["cycles"], 4);
  EXPECT_NEAR(m["forward_velocity"]["in_per_s"].get<double>(), 7.32, 1e-9);
  EXPECT_NEAR(m["forward_velocity"]["m_per_s"].get<double>(), kSpeed, 1e-9);
  const auto& b = m["body_motion"];
  EXPECT_NEAR(b["peak_to_peak_m"].get<double>(), 2 * kBounceAmp, 1e-9);
  EXPECT_NEAR(b["peak_to_peak_in"].get<double>(), 2 * kBounceAmp / kIn, 1e-9);
  EXPECT_NEAR(b["fraction_of_body_height"].get<double>(), 0.12, 1e-9);
  EXPECT_NEAR(b["fraction_of_standing_height"].get<double>(), 0.06, 1e-9);
  ASSERT_EQ(b["per_cycle_in"].size(), 4u);
  EXPECT_NEAR(b["roll_mean_cycle_range_deg"].get<double>(), 0.04 * kDeg, 1e-9);
  EXPECT_NEAR(b["pitch_mean_cycle_range_deg"].get<double>(), 0.02 * kDeg, 1e-9);
  EXPECT_NEAR(b["yaw_range_deg"].get<double>(), 0.001 * 4 * kPeriod * kDeg, 1e-9);
  EXPECT_NEAR(m["air"]["std_litres_per_s"].get<double>(), 3.0 / (0.5 + 4 * kPeriod), 1e-12);
  EXPECT_NEAR(m["real_time"]["factor"].get<double>(), 2.0, 1e-12);
}

// Slip split in two: the gait asks 3 v of the feet, the feet on the ground move back at 2 v in the
// body frame (the rest is the legs' tracking lag), the body makes v of it (the rest is slip). A
// foot in stance but off the ground (its swing-like samples here move forward) must not count.
TEST(WalkingMetrics, GroundSpeedSplitsIntoTheLegsStrokeAndTraction) {
  auto tr = synthetic(0.5 + 4 * kPeriod);
  tr.stance_speed.assign(tr.t.size(), 3 * kSpeed);
  for (std::size_t l = 0; l < 6; ++l)
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
      const bool on_ground = tr.stance[l][k] && tr.foot_contact[l][k];
      tr.foot[l][k].x() = (on_ground ? -2 : 5) * kSpeed * tr.t[k];
    }
  // Central differences straddle the contact edges; make the edges' neighbours agree.
  const auto was = tr.foot_contact;
  for (std::size_t l = 0; l < 6; ++l)
    for (std::size_t k = 1; k + 1 < tr.t.size(); ++k)
      if (!(tr.stance[l][k - 1] && was[l][k - 1] && tr.stance[l][k + 1] && was[l][k + 1])) tr.foot_contact[l][k] = 0;
  const auto m = walking_metrics(tr);
  const auto& f = m["forward_velocity"];
  ASSERT_TRUE(f.contains("ground_over_feet")) << f.dump();
  EXPECT_NEAR(f["ground_over_stroke"].get<double>(), 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(f["stance_feet_speed_in_per_s"].get<double>(), 2 * 7.32, 1e-9);
  EXPECT_NEAR(f["feet_over_stroke"].get<double>(), 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(f["ground_over_feet"].get<double>(), 0.5, 1e-9);
}

TEST(WalkingMetrics, WindowHoldsOnlyWholeCycles) {
  // 3.5 cycles after settle; in the last half cycle the body lurches 1 m forward and drops 5 cm.
  auto tr = synthetic(0.5 + 3.5 * kPeriod);
  const double end = 0.5 + 3 * kPeriod;
  for (std::size_t i = 0; i < tr.t.size(); ++i)
    if (tr.t[i] > end + 0.005) tr.body_pos[i] += Eigen::Vector3d(1.0, 0, -0.05);
  const auto m = walking_metrics(tr);
  EXPECT_EQ(m["window"]["cycles"], 3);
  EXPECT_NEAR(m["window"]["start_s"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(m["window"]["end_s"].get<double>(), end, 1e-9);
  EXPECT_EQ(m["forward_velocity"]["cycles"], 3);
  EXPECT_NEAR(m["forward_velocity"]["in_per_s"].get<double>(), 7.32, 1e-9);
  EXPECT_NEAR(m["body_motion"]["fraction_of_body_height"].get<double>(), 0.12, 1e-9);
  EXPECT_EQ(m["body_motion"]["per_cycle_in"].size(), 3u);
}

TEST(WalkingMetrics, FewerThanOneCycleGivesNullWithAReason) {
  const auto m = walking_metrics(synthetic(0.5 + 0.8 * kPeriod));
  EXPECT_TRUE(m["forward_velocity"]["in_per_s"].is_null());
  EXPECT_NE(m["forward_velocity"]["reason"].get<std::string>().find("fewer than one gait cycle"), std::string::npos);
  EXPECT_TRUE(m["body_motion"]["fraction_of_body_height"].is_null());
  EXPECT_TRUE(m["window"]["cycles"].is_null());
  // Joint errors still use the samples after settle.
  EXPECT_NEAR(m["joints"]["RF.gamma"]["mean_abs_deg"].get<double>(), kOffset * kDeg, 1e-9);
}

TEST(WalkingMetrics, NoCyclePeriodUsesTheWholeWindow) {
  auto tr = synthetic(3.0);
  tr.cycle_period = 0;
  const auto m = walking_metrics(tr);
  EXPECT_TRUE(m["window"]["cycles"].is_null());
  EXPECT_NEAR(m["window"]["end_s"].get<double>(), 3.0, 1e-12);
  EXPECT_NEAR(m["forward_velocity"]["in_per_s"].get<double>(), 7.32, 1e-9);
  EXPECT_NEAR(m["body_motion"]["peak_to_peak_m"].get<double>(), 2 * kBounceAmp, 1e-9);
}

TEST(WalkingMetrics, JointErrorsOfAKnownOffsetAndSine) {
  const auto m = walking_metrics(synthetic(0.5 + 3 * kPeriod));
  const auto& off = m["joints"]["RF.gamma"];
  EXPECT_EQ(off["leg"], "RF");
  EXPECT_NEAR(off["mean_abs_deg"].get<double>(), kOffset * kDeg, 1e-9);
  EXPECT_NEAR(off["max_abs_deg"].get<double>(), kOffset * kDeg, 1e-9);
  EXPECT_NEAR(off["mean_deg"].get<double>(), kOffset * kDeg, 1e-9);
  EXPECT_EQ(off["samples"], 361);  // 3 cycles of 120 samples, both ends included
  const auto& sine = m["joints"]["RF.beta"];
  // Mean of |A sin| over whole cycles is 2A/pi; 120 samples a cycle (and the repeated end
  // sample) put the sampled mean within 0.2 % of that.
  EXPECT_NEAR(sine["mean_abs_deg"].get<double>(), 2 * kSineErr / kPi * kDeg, 2e-3 * kSineErr * kDeg);
  EXPECT_NEAR(sine["max_abs_deg"].get<double>(), kSineErr * kDeg, 1e-9);
  // The samples of whole cycles sum to zero; only the repeated end sample (t = 0.5 s) is left.
  EXPECT_NEAR(sine["mean_deg"].get<double>(), kSineErr * std::sin(2 * kPi * 0.5 / kPeriod) * kDeg / 361, 1e-9);
  EXPECT_NEAR(m["joints"]["LR.ft"]["max_abs_deg"].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(m["joints"].size(), 24u);
}

TEST(WalkingMetrics, FootErrorsInInchesAndMetres) {
  const auto m = walking_metrics(synthetic(0.5 + 3 * kPeriod));
  const auto& rf = m["feet"]["RF"];
  EXPECT_NEAR(rf["mean_norm_m"].get<double>(), std::sqrt(5.0) * 1e-3, 1e-12);
  EXPECT_NEAR(rf["mean_norm_in"].get<double>(), std::sqrt(5.0) * 1e-3 / kIn, 1e-9);
  EXPECT_NEAR(rf["x"]["mean_abs_in"].get<double>(), 0.001 / kIn, 1e-9);
  EXPECT_NEAR(rf["y"]["min_in"].get<double>(), -0.002 / kIn, 1e-9);
  EXPECT_NEAR(rf["x"]["range_m"].get<double>(), 0.0, 1e-12);
  const auto& rm = m["feet"]["RM"];
  EXPECT_NEAR(rm["z"]["range_m"].get<double>(), 0.006, 1e-9);
  EXPECT_NEAR(rm["z"]["range_in"].get<double>(), 0.006 / kIn, 1e-9);
  EXPECT_NEAR(rm["max_norm_m"].get<double>(), 0.003, 1e-9);
}

TEST(WalkingMetrics, AFallingBodyIsFlaggedWhenItDropsBelowSixtyPercent) {
  auto tr = synthetic(4.0);
  // Drops at 0.1 m/s from t = 2.005 s: below 0.6 * 0.2 m = 0.12 m after t = 2.805 s.
  for (std::size_t i = 0; i < tr.t.size(); ++i)
    tr.body_pos[i].z() = tr.t[i] > 2.005 ? kStand - 0.1 * (tr.t[i] - 2.005) : kStand;
  const auto m = walking_metrics(tr);
  EXPECT_TRUE(m["stability"]["fell"].get<bool>());
  EXPECT_DOUBLE_EQ(m["stability"]["fell_at_s"].get<double>(), tr.t[281]);
  EXPECT_NE(m["stability"]["fell_reason"].get<std::string>().find("standing height"), std::string::npos);
  EXPECT_NEAR(m["stability"]["min_body_height_m"].get<double>(), kStand - 0.1 * (4.0 - 2.005), 1e-12);
}

TEST(WalkingMetrics, ATiltedBodyIsFlaggedAndAStandingOneIsNot) {
  auto tr = synthetic(4.0);
  EXPECT_FALSE(walking_metrics(tr)["stability"]["fell"].get<bool>());
  EXPECT_TRUE(walking_metrics(tr)["stability"]["fell_at_s"].is_null());
  // Pitch ramps at 20 deg/s from t = 1 s: past 30 deg after t = 2.5 s (samples 2.5 and 2.51 straddle it).
  for (std::size_t i = 0; i < tr.t.size(); ++i) tr.body_rpy[i].y() = std::max(0.0, tr.t[i] - 1.0025) * 20 / kDeg;
  const auto m = walking_metrics(tr);
  EXPECT_TRUE(m["stability"]["fell"].get<bool>());
  EXPECT_DOUBLE_EQ(m["stability"]["fell_at_s"].get<double>(), tr.t[251]);
  EXPECT_NEAR(m["stability"]["max_abs_pitch_deg"].get<double>(), (4.0 - 1.0025) * 20, 1e-9);
}

TEST(WalkingMetrics, NanSamplesAreSkippedAndCounted) {
  auto tr = synthetic(0.5 + 3 * kPeriod);
  tr.q[0][100] = kNaN;
  tr.q_des[0][200] = kNaN;
  for (std::size_t i = 0; i < tr.t.size(); ++i) tr.q[2][i] = kNaN;
  tr.body_pos[155].z() = kNaN;  // not on a peak (those are at 0.3 + 0.6 k s)
  tr.foot[0][120] = Eigen::Vector3d::Constant(kNaN);
  const auto m = walking_metrics(tr);
  EXPECT_EQ(m["joints"]["RF.gamma"]["nan_samples"], 2);
  EXPECT_NEAR(m["joints"]["RF.gamma"]["mean_abs_deg"].get<double>(), kOffset * kDeg, 1e-9);
  EXPECT_TRUE(m["joints"]["RF.alpha"]["mean_abs_deg"].is_null());
  EXPECT_TRUE(m["joints"]["RF.alpha"].contains("reason"));
  EXPECT_EQ(m["feet"]["RF"]["nan_samples"], 1);
  EXPECT_NEAR(m["body_motion"]["fraction_of_body_height"].get<double>(), 0.12, 1e-9);
  EXPECT_NEAR(m["forward_velocity"]["in_per_s"].get<double>(), 7.32, 1e-9);
  // NaN where the window ends: no speed rather than a wrong one.
  tr.body_pos.back().x() = kNaN;
  const auto e = walking_metrics(tr);
  EXPECT_TRUE(e["forward_velocity"]["in_per_s"].is_null());
  EXPECT_TRUE(e["forward_velocity"].contains("reason"));
}

TEST(WalkingMetrics, EmptyAndMismatchedTracesGiveReasonsNotCrashes) {
  const auto m = walking_metrics(WalkingTrace{});
  EXPECT_EQ(m["samples"], 0);
  EXPECT_TRUE(m["forward_velocity"]["in_per_s"].is_null());
  EXPECT_TRUE(m["stability"]["fell"].is_null());
  EXPECT_TRUE(m["real_time"]["factor"].is_null());
  EXPECT_TRUE(m["window"].contains("reason"));
  auto tr = synthetic(2.0);
  tr.q[3].pop_back();
  tr.body_rpy.clear();
  tr.settle = 10.0;
  const auto s = walking_metrics(tr);
  EXPECT_NE(s["window"]["reason"].get<std::string>().find("no samples after the settle time"), std::string::npos);
  EXPECT_TRUE(s["joints"]["RF.cf"]["mean_abs_deg"].is_null());
  EXPECT_FALSE(s["stability"]["fell"].get<bool>());  // the fall check covers the whole run
  EXPECT_TRUE(s["stability"].contains("tilt_check"));
  tr.settle = 0.5;
  EXPECT_NE(walking_metrics(tr)["joints"]["RF.cf"]["reason"].get<std::string>().find("samples"), std::string::npos);
}

TEST(WalkingMetrics, ContactsAreCountedPerPart) {
  auto tr = synthetic(2.0);
  tr.contacts = {{0.7, 1, "tibia", true}, {0.8, 1, "tibia", false}, {1.1, 4, "femur", true}, {1.5, -1, "body", true}, {1.6, 1, "tibia", true}};
  const auto m = walking_metrics(tr);
  EXPECT_EQ(m["contacts"]["counts"]["tibia"], 2);
  EXPECT_EQ(m["contacts"]["counts"]["femur"], 1);
  EXPECT_EQ(m["contacts"]["counts"]["body"], 1);
  EXPECT_EQ(m["contacts"]["counts"]["coxa_I"], 0);
  EXPECT_EQ(m["contacts"]["total"], 4);
  ASSERT_EQ(m["contacts"]["events"].size(), 5u);
  EXPECT_EQ(m["contacts"]["events"][2]["leg"], "LM");
  EXPECT_EQ(m["contacts"]["events"][3]["leg"], "body");
  EXPECT_EQ(m["contacts"]["events"][1]["start"], false);
}

TEST(WalkingMetrics, ClearanceIsTheLowestHeightPerLegInSwingAndInStance) {
  auto tr = synthetic(2.4);
  EXPECT_TRUE(walking_metrics(tr)["clearance"].contains("reason"));  // none computed: said so
  // Heights known per sample: the CF joint dips to 1 cm in RF's swing at t = 1.0 s (inside the
  // window) and to 0.5 cm at t = 0.2 s (before settle: not counted); 3 cm elsewhere.
  tr.clearance.assign(6, std::vector<std::array<double, 3>>(tr.t.size(), {0.05, 0.03, 0.02}));
  auto sample = [&](double t) { return static_cast<std::size_t>(std::lround(t * 100)); };
  ASSERT_EQ(tr.stance[0][sample(0.9)], 0);  // RF in swing at 0.9 s
  tr.clearance[0][sample(0.9)][1] = 0.01;
  tr.clearance[0][sample(0.2)][1] = 0.005;
  ASSERT_EQ(tr.stance[3][sample(1.0)], 1);  // LF in stance at 1.0 s
  tr.clearance[3][sample(1.0)][2] = 0.004;
  const auto c = walking_metrics(tr)["clearance"];
  EXPECT_NEAR(c["legs"]["RF"]["cf"]["swing_min_in"].get<double>(), 0.01 / kIn, 1e-9);
  EXPECT_NEAR(c["legs"]["RF"]["cf"]["stance_min_in"].get<double>(), 0.03 / kIn, 1e-9);
  EXPECT_NEAR(c["legs"]["LF"]["ft"]["stance_min_in"].get<double>(), 0.004 / kIn, 1e-9);
  EXPECT_NEAR(c["legs"]["LF"]["ft"]["swing_min_in"].get<double>(), 0.02 / kIn, 1e-9);
  EXPECT_NEAR(c["all_legs"]["cf"]["swing_min_in"].get<double>(), 0.01 / kIn, 1e-9);
  EXPECT_NEAR(c["all_legs"]["coxa_I_end"]["stance_min_in"].get<double>(), 0.05 / kIn, 1e-9);
  // The report rows carry the lowest of all legs.
  bool found = false;
  auto m = walking_metrics(tr);
  m["run"] = {{"mode", "ground"}, {"gait", "tripod"}};
  for (const auto& r : walking_report_metrics(m))
    if (r.name == "min CF joint clearance in swing") {
      EXPECT_NEAR(r.value, 0.01 / kIn, 1e-9);
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST(WalkingMetrics, ForwardReachAndBetaRangeOfWholeSwings) {
  auto tr = synthetic(3.6);
  // beta turns 0.2 rad in every swing: 0.1 rad at its first sample, 0.3 rad after. RM is in swing
  // when the window opens (0.5 s, its swing runs 0 .. 0.6 s): that part swing, 0 rad of range,
  // must not count.
  for (const char* leg : {"RF", "RM"}) {
    const auto l = static_cast<std::size_t>(std::string(leg) == "RF" ? 0 : 1);
    const auto j = static_cast<std::size_t>(std::find(tr.joint_names.begin(), tr.joint_names.end(), std::string(leg) + ".beta") - tr.joint_names.begin());
    for (std::size_t k = 0; k < tr.t.size(); ++k) {
      const bool swing = !tr.stance[l][k], starts = swing && (k == 0 || tr.stance[l][k - 1]);
      tr.q[j][k] = !swing ? -1.0 : starts ? 0.1 : 0.3;
    }
  }
  ASSERT_EQ(tr.stance[1][50], 0) << "RM in swing at 0.5 s";
  const auto m = walking_metrics(tr)["swing_use"]["legs"];
  EXPECT_NEAR(m["RF"]["beta_range_per_swing_deg"].get<double>(), 0.2 * kDeg, 1e-9);
  EXPECT_NEAR(m["RM"]["beta_range_per_swing_deg"].get<double>(), 0.2 * kDeg, 1e-9);
  // The foot's x runs 0.1 + 0.05 cos(wt) (RF measured 1 mm ahead): its farthest forward point.
  EXPECT_NEAR(m["RF"]["foot_forward_reach_in"].get<double>(), 0.151 / kIn, 1e-6);
  EXPECT_NEAR(m["RM"]["foot_forward_reach_in"].get<double>(), 0.15 / kIn, 1e-6);
  auto full = walking_metrics(tr);
  full["run"] = {{"mode", "ground"}, {"gait", "tripod"}};
  int rows = 0;
  for (const auto& r : walking_report_metrics(full)) {
    if (r.name == "RF beta range per swing") {
      EXPECT_NEAR(r.value, 0.2 * kDeg, 1e-9);
      ++rows;
    }
    if (r.name == "RF foot forward reach") {
      EXPECT_NEAR(r.value, 0.151 / kIn, 1e-6);
      ++rows;
    }
  }
  EXPECT_EQ(rows, 2);
}

TEST(WalkingMetrics, ClearanceHeightsAreForwardKinematicsAboveTheGround) {
  const auto model = test::robot5();
  auto tr = synthetic(0.1);
  // Body level at 0.3 m, then pitched nose-down by 0.2 rad; ground 2 cm up under x > 0.
  tr.body_rpy[0] = Eigen::Vector3d::Zero();
  tr.body_pos[0] = Eigen::Vector3d(0, 0, 0.3);
  tr.body_rpy[1] = Eigen::Vector3d(0, 0.2, 0);
  tr.body_pos[1] = Eigen::Vector3d(0, 0, 0.3);
  const auto ground = [](double x, double) { return x > 0 ? 0.02 : 0.0; };
  const auto h = clearance_heights(model, tr, ground);
  ASSERT_EQ(h.size(), 6u);
  const auto& rf = model.leg("RF");
  std::vector<double> q;
  for (std::size_t j = 0; j < tr.joint_leg.size(); ++j)
    if (tr.joint_leg[j] == 0) q.push_back(tr.q[j][0]);
  const auto pose = kinematics::forward_kinematics(rf, q);
  EXPECT_NEAR(h[0][0][1], 0.3 + pose.body_frame[2].z() - (pose.body_frame[2].x() > 0 ? 0.02 : 0.0), 1e-12);  // CF
  EXPECT_NEAR(h[0][0][2], 0.3 + pose.body_frame[3].z() - (pose.body_frame[3].x() > 0 ? 0.02 : 0.0), 1e-12);  // FT
  // Pitched: a front point at x > 0 in the body frame sinks by about x sin(0.2) (the joint angles changed a little too).
  std::vector<double> q1;
  for (std::size_t j = 0; j < tr.joint_leg.size(); ++j)
    if (tr.joint_leg[j] == 0) q1.push_back(tr.q[j][1]);
  const Eigen::Vector3d cf1 = kinematics::forward_kinematics(rf, q1).body_frame[2];
  const Eigen::Vector3d w = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) * cf1;
  EXPECT_NEAR(h[0][1][1], 0.3 + w.z() - (w.x() > 0 ? 0.02 : 0.0), 1e-12);
  EXPECT_LT(w.z(), cf1.z());  // positive pitch about y lowers the front
}

nlohmann::json metrics_of(const WalkingTrace& tr, const char* mode, const char* gait) {
  auto m = walking_metrics(tr);
  m["run"] = {{"mode", mode}, {"gait", gait}};
  return m;
}

TEST(WalkingMetrics, ReportRowsCarryTheSeedValuesOfTheSameKindOfRun) {
  const auto rows = walking_report_metrics(metrics_of(synthetic(0.5 + 3 * kPeriod), "ground", "tripod"));
  const auto j = record::metrics_json(rows);  // throws on duplicate names
  EXPECT_NEAR(j["forward velocity"]["value"].get<double>(), 7.32, 1e-9);
  EXPECT_EQ(j["forward velocity"]["unit"], "in/s");
  EXPECT_NE(j["forward velocity"]["seed"].get<std::string>().find("7.32"), std::string::npos);
  EXPECT_EQ(j["forward velocity"]["seed"].get<std::string>().find("6.47"), std::string::npos) << "one gait's number only";
  EXPECT_NEAR(j["body bounce / body thickness"]["value"].get<double>(), 12.0, 1e-7);
  // The seed's 12 % beside the centre-of-mass row only (the README says why).
  const std::string com_row = "body bounce / seed COM height above the feet (12.5 in)";
  EXPECT_NE(j[com_row]["seed"].get<std::string>().find("12 (fig. 65"), std::string::npos);
  for (const char* other : {"body bounce / body thickness", "body bounce / seed standing height (18 in)", "body bounce / our standing height"})
    EXPECT_FALSE(j[other].contains("seed")) << other;
  EXPECT_EQ(j["fell"]["value"], 0.0);
  EXPECT_TRUE(j["fell at"]["value"].is_null());
  EXPECT_EQ(j["fell at"]["why"], "the robot did not fall");
  EXPECT_NEAR(j["RF.gamma mean |error|"]["value"].get<double>(), kOffset * kDeg, 1e-9);
  EXPECT_EQ(j["air used at standard conditions"]["unit"], "L");
  // The Cruse number beside a Cruse run; none beside supported walking (the seed's are ground runs).
  const auto cruse = record::metrics_json(walking_report_metrics(metrics_of(synthetic(0.5 + 3 * kPeriod), "ground", "cruse")));
  EXPECT_NE(cruse["forward velocity"]["seed"].get<std::string>().find("6.47"), std::string::npos);
  const auto supported = record::metrics_json(walking_report_metrics(metrics_of(synthetic(0.5 + 3 * kPeriod), "supported", "tripod")));
  EXPECT_FALSE(supported["forward velocity"].contains("seed"));
  EXPECT_FALSE(supported["body bounce / seed COM height above the feet (12.5 in)"].contains("seed"));
  // An empty trace still gives rows, with nulls and why.
  const auto empty = record::metrics_json(walking_report_metrics(metrics_of(WalkingTrace{}, "ground", "tripod")));
  EXPECT_TRUE(empty["forward velocity"]["value"].is_null());
  EXPECT_EQ(empty["forward velocity"]["why"], "the trace has no samples");
}

TEST(WalkingMetrics, AirWalkingLeavesOutBodyMotionAndCruseSaysWhyItHasNoCycles) {
  auto tr = synthetic(0.5 + 3 * kPeriod);
  tr.cycle_period = 0;  // the Cruse network: no fixed period
  const auto j = record::metrics_json(walking_report_metrics(metrics_of(tr, "air", "cruse")));
  for (const char* gone : {"forward velocity", "forward velocity (SI)", "body bounce / body thickness", "body bounce / seed COM height above the feet (12.5 in)", "body bounce peak-to-peak",
                           "roll range per cycle", "min body height", "fell", "fell at"})
    EXPECT_FALSE(j.contains(gone)) << gone << " is zero by construction when the body is held";
  EXPECT_TRUE(j.contains("RF.gamma mean |error|"));
  EXPECT_TRUE(j["whole cycles used"]["value"].is_null());
  EXPECT_NE(j["whole cycles used"]["why"].get<std::string>().find("no fixed cycle period"), std::string::npos) << j["whole cycles used"];
}

TEST(WalkingMetrics, JointErrorsAreOneTableOfJointsByLegs) {
  const auto m = metrics_of(synthetic(0.5 + 3 * kPeriod), "ground", "tripod");
  const auto t = walking_joint_error_table(m);
  ASSERT_EQ(t.header, (std::vector<std::string>{"joint", "RF", "RM", "RR", "LF", "LM", "LR"}));
  ASSERT_EQ(t.rows.size(), 5u);  // gamma, beta, alpha, cf, ft
  EXPECT_EQ(t.rows[0][0], "gamma");
  EXPECT_EQ(t.rows[0][1], fmt::format("{:.2f} / {:.2f}", kOffset * kDeg, kOffset * kDeg));
  EXPECT_EQ(t.rows[0][3], "-") << "the rear leg has no gamma joint";
  EXPECT_EQ(t.rows[2][0], "alpha");
  EXPECT_EQ(t.rows[2][3], "-") << "nor an alpha joint";
  // The report's rows leave the 48 per-joint rows to the table; metrics.json keeps them.
  const auto without = walking_report_metrics(m, false), with = walking_report_metrics(m);
  EXPECT_EQ(with.size() - without.size(), 2 * 24u);
}

// Width and height of a PNG that libpng decodes completely, and whether it has any pixel near `rgb`.
struct PngInfo {
  int w = 0, h = 0;
  bool has_colour = false;
};
PngInfo read_png(const fs::path& p, std::array<int, 3> rgb) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  PngInfo out;
  if (!png_image_begin_read_from_file(&img, p.c_str())) return out;
  img.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> px(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, px.data(), 0, nullptr)) return out;
  out.w = static_cast<int>(img.width);
  out.h = static_cast<int>(img.height);
  for (std::size_t i = 0; i + 2 < px.size() && !out.has_colour; i += 3)
    out.has_colour = std::abs(px[i] - rgb[0]) < 8 && std::abs(px[i + 1] - rgb[1]) < 8 && std::abs(px[i + 2] - rgb[2]) < 8;
  return out;
}

TEST(WalkingFigures, WritesTheFourFiguresAsPngs) {
  const auto dir = test::fresh_temp_dir("walking-figures");
  write_walking_figures(synthetic(3.0), dir, plot::Formats{}, "RF");
  const std::array<int, 3> blue = {0, 114, 178}, vermillion = {213, 94, 0};
  for (const char* stem : {"joint_angles_RF", "foot_paths", "body_bounce", "footfall"}) {
    const auto p = dir / (std::string(stem) + ".png");
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 1000u) << p;
    const auto info = read_png(p, blue);
    EXPECT_GT(info.w, 0) << p;
    EXPECT_TRUE(info.has_colour) << p << " has no blue series";
  }
  EXPECT_TRUE(read_png(dir / "joint_angles_RF.png", vermillion).has_colour);  // the desired angles
  const auto footfall = read_png(dir / "footfall.png", blue);
  EXPECT_EQ(footfall.w, 1000);
  EXPECT_EQ(footfall.h, 500);
  if (!HasFailure()) fs::remove_all(dir);  // kept for a look when something failed
}

TEST(WalkingFigures, AirWalkingWithoutContactsAndAnotherLeg) {
  const auto dir = test::fresh_temp_dir("walking-figures-air");
  auto tr = synthetic(2.0);
  tr.foot_contact.clear();
  tr.body_rpy.clear();
  write_walking_figures(tr, dir, plot::Formats{}, "LR");
  for (const char* stem : {"joint_angles_LR", "foot_paths", "body_bounce", "footfall"})
    EXPECT_GT(fs::file_size(dir / (std::string(stem) + ".png")), 1000u) << stem;
  EXPECT_FALSE(fs::exists(dir / "joint_angles_RF.png"));
  EXPECT_THROW(write_walking_figures(tr, dir, plot::Formats{}, "XX"), InputError);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace blaberus::tasks
