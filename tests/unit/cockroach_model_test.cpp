// The cockroach model (scenarios/robots/cockroach.yaml): five joints on every leg, its geometry,
// its mirror symmetry, its standing pose, and the gamma rotation test's offsets
// (walking.initial.offsets: positive turns every foot away from the body's centre).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "assemble/initial_pose.h"
#include "kinematics/forward.h"
#include "model/pose.h"
#include "test_support.h"

using namespace blaberus;

namespace {

constexpr double kIn = 0.0254;

model::Model cockroach(const std::string& rom = "") {
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(test::source_dir() / "scenarios/robots/cockroach.yaml", {}, &sources);
  return model::compile_model(cfg, rom, &sources);
}

std::vector<double> standing(const model::Model& m, const char* pose) {
  return model::load_pose(m, test::source_dir() / "scenarios/poses" / pose).joint_vector();
}

std::span<const double> leg_q(const std::vector<double>& q, const model::LegModel& leg) {
  return std::span<const double>(q).subspan(static_cast<std::size_t>(leg.first_joint), static_cast<std::size_t>(leg.dof()));
}

Eigen::Vector3d foot_in_body(const model::LegModel& leg, std::span<const double> q) { return leg.attachment + kinematics::foot_position(leg, q); }

TEST(CockroachModel, EveryLegHasTheAnimalsFiveJointsThirtyInAll) {
  const auto m = cockroach();
  EXPECT_EQ(m.rom_set, "animal");
  ASSERT_EQ(m.legs.size(), 6u);
  const std::vector<std::string> five{"gamma", "beta", "alpha", "cf", "ft"};
  for (const auto& leg : m.legs) EXPECT_EQ(leg.joints, five) << leg.name;
  EXPECT_EQ(m.joint_count(), 30);
  EXPECT_EQ(m.valve_count(), 120);
  // Robot V's other ROM sets do not fit five-joint middle and rear legs: the file removes them.
  EXPECT_EQ(m.rom_sets, std::vector<std::string>{"animal"});
  EXPECT_THROW((void)cockroach("design"), InputError);
}

TEST(CockroachModel, KeepsRobotVsLinkLengthsWithTheCoxaAlongTheLateralAxis) {
  const auto m = cockroach();
  const auto r5 = test::robot5();
  for (const auto& leg : m.legs) {
    const auto& v = r5.leg(leg.name);
    EXPECT_NEAR(leg.l1.norm(), v.l1.norm(), 1e-12) << leg.name;
    EXPECT_NEAR(leg.l2.norm(), v.l2.norm(), 1e-12) << leg.name;
    EXPECT_NEAR(leg.l3.norm(), v.l3.norm(), 1e-12) << leg.name;
    EXPECT_NEAR(leg.l4.norm(), v.l4.norm(), 1e-12) << leg.name;
    // Robot III (figure 90a): at zero, coxa I points straight out from the body.
    const auto p = kinematics::forward_kinematics(leg, std::vector<double>(5, 0.0));
    const double out = leg.side == model::Side::Right ? -1.0 : 1.0;
    EXPECT_NEAR(p.bc_frame[1].x(), 0.0, 1e-12) << leg.name;
    EXPECT_NEAR(p.bc_frame[1].y(), out * leg.l1.norm(), 1e-12) << leg.name;
  }
}

TEST(CockroachModel, GammaTurnsEveryFootAboutTheVerticalAxisAtItsHeight) {
  const auto m = cockroach();
  const auto q = standing(m, "cockroach_standing.yaml");
  for (const auto& leg : m.legs) {
    std::vector<double> a(leg_q(q, leg).begin(), leg_q(q, leg).end());
    const Eigen::Vector3d before = kinematics::foot_position(leg, a);
    a[0] += 0.3;
    const Eigen::Vector3d after = kinematics::foot_position(leg, a);
    EXPECT_NEAR(after.z(), before.z(), 1e-12) << leg.name << ": gamma's axis is vertical";
    EXPECT_NEAR(after.head<2>().norm(), before.head<2>().norm(), 1e-12) << leg.name << ": a circle about the BC joint";
    EXPECT_GT((after - before).norm(), 0.5 * kIn) << leg.name;
  }
}

TEST(CockroachModel, LeftLegsAreTheMirrorImageOfTheRightOnes) {
  const auto m = cockroach();
  std::mt19937 rng(7);
  for (const char* pair : {"F", "M", "R"}) {
    const auto& right = m.leg(std::string("R") + pair);
    const auto& left = m.leg(std::string("L") + pair);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> qr, ql;
      for (int j = 0; j < right.dof(); ++j) {
        const auto& r = right.rom[static_cast<std::size_t>(j)];
        const double a = std::uniform_real_distribution<double>(r.min, r.max)(rng);
        qr.push_back(a);
        ql.push_back(left.mirror_sign[static_cast<std::size_t>(j)] * a);
        // The left ROM is the right one mirrored by the same sign rule.
        const auto& l = left.rom[static_cast<std::size_t>(j)];
        EXPECT_GE(ql.back(), l.min - 1e-12) << left.name << "." << left.joints[static_cast<std::size_t>(j)];
        EXPECT_LE(ql.back(), l.max + 1e-12) << left.name << "." << left.joints[static_cast<std::size_t>(j)];
      }
      const Eigen::Vector3d fr = foot_in_body(right, qr), fl = foot_in_body(left, ql);
      EXPECT_NEAR(fl.x(), fr.x(), 1e-12);
      EXPECT_NEAR(fl.y(), -fr.y(), 1e-12);
      EXPECT_NEAR(fl.z(), fr.z(), 1e-12);
    }
  }
}

TEST(CockroachModel, StandingPoseHasEveryFootOnOnePlaneInsideTheAnimalRom) {
  const auto m = cockroach();
  const auto q = standing(m, "cockroach_standing.yaml");
  ASSERT_EQ(q.size(), 30u);
  double front_x = 0, middle_x = 0, rear_x = 0;
  for (const auto& leg : m.legs) {
    const auto a = leg_q(q, leg);
    for (int j = 0; j < leg.dof(); ++j) {
      const auto& r = leg.rom[static_cast<std::size_t>(j)];
      EXPECT_GE(a[static_cast<std::size_t>(j)], r.min) << leg.name << "." << leg.joints[static_cast<std::size_t>(j)];
      EXPECT_LE(a[static_cast<std::size_t>(j)], r.max) << leg.name << "." << leg.joints[static_cast<std::size_t>(j)];
    }
    const Eigen::Vector3d f = foot_in_body(leg, a);
    EXPECT_NEAR(f.z(), -7.0 * kIn, 0.01 * kIn) << leg.name;
    EXPECT_GT(std::abs(f.y()), std::abs(leg.attachment.y()) + 4 * kIn) << leg.name << ": the foot stands out from the body";
    (leg.type == "front" ? front_x : leg.type == "middle" ? middle_x : rear_x) = f.x();
  }
  EXPECT_GT(front_x, middle_x);
  EXPECT_GT(middle_x, rear_x);
}

// The offsets' sign: a positive offset moves every foot away from the body's middle (x = 0)
// along the body, a negative one toward it, on both sides alike.
TEST(GammaOffsets, PositiveMovesEveryFootAwayFromTheBodysMiddle) {
  for (const bool roach : {true, false}) {
    const auto m = roach ? cockroach() : test::robot5();
    const auto q = standing(m, roach ? "cockroach_standing.yaml" : "standing.yaml");
    assemble::OffsetProblem problem;
    const auto out = assemble::offset_pose(m, q, {{"gamma", 0.2}}, &problem);
    const auto in = assemble::offset_pose(m, q, {{"gamma", -0.2}}, &problem);
    ASSERT_TRUE(problem.message.empty()) << problem.message;
    int turned = 0;
    for (const auto& leg : m.legs) {
      const double x0 = foot_in_body(leg, leg_q(q, leg)).x();
      const double away = x0 > 0 ? 1.0 : -1.0;
      const double moved_out = away * (foot_in_body(leg, leg_q(out, leg)).x() - x0);
      const double moved_in = away * (foot_in_body(leg, leg_q(in, leg)).x() - x0);
      const int g = leg.joint_index("gamma");
      if (g < 0) {
        EXPECT_EQ(moved_out, 0.0) << leg.name << " has no gamma: untouched";
        continue;
      }
      ++turned;
      EXPECT_GT(moved_out, 0.5 * kIn) << leg.name;
      EXPECT_LT(moved_in, -0.5 * kIn) << leg.name;
      const std::size_t k = static_cast<std::size_t>(leg.first_joint + g);
      EXPECT_NEAR(std::abs(out[k] - q[k]), 0.2, 1e-12) << leg.name;
      // Only gamma moves.
      for (int j = 0; j < leg.dof(); ++j)
        if (j != g) EXPECT_EQ(out[static_cast<std::size_t>(leg.first_joint + j)], q[static_cast<std::size_t>(leg.first_joint + j)]);
    }
    EXPECT_EQ(turned, roach ? 6 : 2);
    // Mirror: each left leg turns by the opposite engine angle, the same way physically.
    for (const char* pair : {"F", "M", "R"}) {
      const auto& r = m.leg(std::string("R") + pair);
      const auto& l = m.leg(std::string("L") + pair);
      const auto kr = static_cast<std::size_t>(r.first_joint), kl = static_cast<std::size_t>(l.first_joint);
      EXPECT_NEAR(out[kl] - q[kl], -(out[kr] - q[kr]), 1e-12) << pair;
    }
  }
}

TEST(GammaOffsets, FrontFeetGoForwardAndRearFeetBackwardWhenTurnedOutward) {
  const auto m = cockroach();
  const auto q = standing(m, "cockroach_standing.yaml");
  const auto out = assemble::offset_pose(m, q, {{"gamma", 0.2}}, nullptr);
  const auto& rf = m.leg("RF");
  const auto& rr = m.leg("RR");
  EXPECT_GT(foot_in_body(rf, leg_q(out, rf)).x(), foot_in_body(rf, leg_q(q, rf)).x());
  EXPECT_LT(foot_in_body(rr, leg_q(out, rr)).x(), foot_in_body(rr, leg_q(q, rr)).x());
}

TEST(GammaOffsets, AnUnknownJointOrAnAngleBeyondTheRomIsAProblemAndChangesNothing) {
  const auto m = test::robot5();
  const auto q = standing(m, "standing.yaml");
  assemble::OffsetProblem p;
  EXPECT_EQ(assemble::offset_pose(m, q, {{"gama", 0.1}}, &p), q);
  EXPECT_EQ(p.joint, "gama");
  EXPECT_NE(p.message.find("no leg"), std::string::npos) << p.message;
  // Robot V's front gamma stands at -32 deg in a -52.16..-12.16 deg ROM: 0.5 rad (28.6 deg) leaves it.
  p = {};
  EXPECT_EQ(assemble::offset_pose(m, q, {{"gamma", 0.5}}, &p), q);
  EXPECT_NE(p.message.find("outside its ROM"), std::string::npos) << p.message;
  p = {};
  (void)assemble::offset_pose(m, q, {{"gamma", 0.3}}, &p);
  EXPECT_TRUE(p.message.empty()) << p.message;
}

}  // namespace
