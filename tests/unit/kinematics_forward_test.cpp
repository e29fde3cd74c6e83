// Forward kinematics against the seed's appendix code, transcribed independently (a literal
// Python transcription of forward_rf/lf/rm/lm/rr/lr, run on the seed's "Yobotics" input angles)
// and against a pose worked by hand.
#include <gtest/gtest.h>

#include <numbers>

#include "kinematics/forward.h"
#include "model/angle_convention.h"
#include "test_support.h"

using namespace blaberus;

namespace {

constexpr double kIn = 0.0254;
double deg(double d) { return d * std::numbers::pi / 180.0; }

struct AppendixCase {
  const char* leg;
  std::vector<double> q_deg;  // appendix ("yobotics") input angles
  std::array<double, 3> foot_in;
};

// Output of the literal appendix transcription (inches). The front legs' coxa inclination in
// robot5.yaml (32.16226 deg) reproduces the appendix l1 = (-2.37, -3.769) to 1e-5 in.
const std::vector<AppendixCase> kAppendix = {
    {"RF", {0, 0, 0, 0, 0}, {-5.370000000, -19.478000000, 0.000000000}},
    {"RF", {10, -30, 50, 40, -20}, {7.818451516, -11.578101824, -9.087859434}},
    {"RF", {-15, -60, 55, 10, 25}, {6.350922680, -14.256083107, -6.855591945}},
    {"LF", {0, 0, 0, 0, 0}, {-5.370000000, 19.478000000, 0.000000000}},
    {"LF", {-10, -30, -50, -40, 20}, {7.818451516, 11.578101824, -9.087859434}},
    {"LF", {12, -55, -60, -20, -10}, {7.556283819, 12.911335846, -7.621916303}},
    {"RM", {0, 0, 0, 0}, {-16.192929059, -12.874432201, 0.000000000}},
    {"RM", {-30, 45, 15, 10}, {-4.568915649, -14.346465242, -10.224272570}},
    {"RM", {-45, 35, 25, -30}, {-6.049037610, -15.625408675, -8.860102030}},
    {"LM", {0, 0, 0, 0}, {-16.192929059, 12.874432201, 0.000000000}},
    {"LM", {-30, -45, -15, -10}, {-4.568915649, 14.346465242, -10.224272570}},
    {"LM", {-40, -50, -25, 20}, {-2.757171896, 14.515084591, -10.772163440}},
    {"RR", {0, 0, 0}, {-6.196655798, -16.611241236, -2.750000000}},
    {"RR", {-10, 20, 30}, {2.194962773, -12.300378525, 3.953367673}},
    {"RR", {0, 35, -35}, {-2.351951938, -15.211478059, -0.530259191}},
    {"LR", {0, 0, 0}, {-6.196655798, 16.611241236, -2.750000000}},
    {"LR", {-10, -20, -30}, {2.194962773, 12.300378525, 3.953367673}},
    {"LR", {3, -35, 25}, {-0.861789187, 15.065042054, -0.088278987}},
};

TEST(ForwardKinematics, MatchesTheAppendixCodeOnEveryLeg) {
  const auto m = test::robot5();
  for (const auto& c : kAppendix) {
    const auto& leg = m.leg(c.leg);
    std::vector<double> q;
    for (double d : c.q_deg) q.push_back(deg(d));
    const auto qe = model::to_engine(leg, q, model::AngleConvention::Yobotics);
    const model::Vector3d foot = kinematics::foot_position(leg, qe) / kIn;  // not auto: an Eigen expression would dangle
    SCOPED_TRACE(c.leg);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(foot(a), c.foot_in[static_cast<std::size_t>(a)], 2e-4);
    // The full pose and the fast path agree exactly.
    const auto pose = kinematics::forward_kinematics(leg, qe);
    EXPECT_LT((pose.foot() - foot * kIn).norm(), 1e-12);
  }
}

// Engine convention, right front, all angles zero, by hand: C01 = Rz(32.16226 deg), C12 = I,
// l3 = 5.864 Rz(90) d2 and l4 = 5.80 d2 with d2 = (-3, -4.045)/5.03602, so
// l1 + l2 + l3 + l4 = (-4.11508, -15.96579, 0); rotated by 32.16226 deg: (5.01530, -15.70628, 0).
TEST(ForwardKinematics, RightFrontZeroPoseByHand) {
  const auto m = test::robot5();
  const std::vector<double> q(5, 0.0);
  const auto pose = kinematics::forward_kinematics(m.leg("RF"), q);
  EXPECT_NEAR(pose.foot().x() / kIn, 5.01530, 2e-4);
  EXPECT_NEAR(pose.foot().y() / kIn, -15.70628, 2e-4);
  EXPECT_NEAR(pose.foot().z() / kIn, 0.0, 1e-12);
  // Segment lengths between consecutive points are the table 1 lengths.
  const double table[4] = {4.452, 5.036, 5.864, 5.80};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR((pose.bc_frame[i + 1] - pose.bc_frame[i]).norm() / kIn, table[i], 5e-3);
  // Body frame = BC frame + attachment.
  EXPECT_LT((pose.body_frame[4] - pose.bc_frame[4] - m.leg("RF").attachment).norm(), 1e-12);
}

TEST(ForwardKinematics, LeftLegsMirrorRightLegsUnderTheSignRule) {
  const auto m = test::robot5();
  const std::pair<const char*, const char*> pairs[] = {{"RF", "LF"}, {"RM", "LM"}, {"RR", "LR"}};
  for (const auto& [right, left] : pairs) {
    const auto& r = m.leg(right);
    const auto& l = m.leg(left);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> qr, ql;
      for (int j = 0; j < r.dof(); ++j) {
        const auto& rom = r.rom[static_cast<std::size_t>(j)];
        const double t = ((trial * 7 + j * 3) % 11) / 10.0;
        const double v = rom.min + t * (rom.max - rom.min);
        qr.push_back(v);
        ql.push_back(l.mirror_sign[static_cast<std::size_t>(j)] * v);  // gamma, alpha, cf, ft negated
      }
      const auto pr = kinematics::forward_kinematics(r, qr);
      const auto pl = kinematics::forward_kinematics(l, ql);
      for (int i = 0; i < kinematics::LegPose::kPoints; ++i) {
        EXPECT_NEAR(pr.bc_frame[i].x(), pl.bc_frame[i].x(), 1e-12);
        EXPECT_NEAR(pr.bc_frame[i].y(), -pl.bc_frame[i].y(), 1e-12);
        EXPECT_NEAR(pr.bc_frame[i].z(), pl.bc_frame[i].z(), 1e-12);
      }
    }
  }
}

TEST(ForwardKinematics, WrongNumberOfAnglesIsAnInputError) {
  const auto m = test::robot5();
  const std::vector<double> q(3, 0.0);
  EXPECT_THROW(kinematics::forward_kinematics(m.leg("RF"), q), InputError);
}

TEST(ForwardKinematics, CoxaInclinationVariantTurnsCoxaIToTheLateralAxis) {
  const auto m = test::robot5("", {{"robot.legs.front.coxa_inclination", "0deg"}});
  const auto& leg = m.leg("RF");
  const std::vector<double> q(5, 0.0);
  const auto pose = kinematics::forward_kinematics(leg, q);
  EXPECT_NEAR(pose.bc_frame[1].x(), 0.0, 1e-12);
  EXPECT_NEAR(pose.bc_frame[1].y() / kIn, -4.45222, 1e-4);
  EXPECT_NE(m.fingerprint, test::robot5().fingerprint);
}

}  // namespace
