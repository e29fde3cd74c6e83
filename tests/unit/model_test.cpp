// The compiled Robot V model: sizes, orders, ROM sets, conventions, fingerprint, and the
// consistency checks of the compile step.
#include <gtest/gtest.h>

#include <numbers>

#include "model/angle_convention.h"
#include "test_support.h"

using namespace blaberus;

namespace {

double deg(double d) { return d * std::numbers::pi / 180.0; }
constexpr double kLb = 0.45359237;

TEST(Model, Robot5HasTwentyFourJointsAndNinetySixValvesInCanonicalOrder) {
  const auto m = test::robot5();
  ASSERT_EQ(m.legs.size(), 6u);
  const char* order[] = {"RF", "RM", "RR", "LF", "LM", "LR"};
  const int dofs[] = {5, 4, 3, 5, 4, 3};
  int first = 0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(m.legs[static_cast<std::size_t>(i)].name, order[i]);
    EXPECT_EQ(m.legs[static_cast<std::size_t>(i)].dof(), dofs[i]);
    EXPECT_EQ(m.legs[static_cast<std::size_t>(i)].first_joint, first);
    first += dofs[i];
  }
  EXPECT_EQ(m.joint_count(), 24);
  EXPECT_EQ(m.valve_count(), 96);
  EXPECT_EQ(m.leg("RF").joints, (std::vector<std::string>{"gamma", "beta", "alpha", "cf", "ft"}));
  EXPECT_EQ(m.leg("RR").joints, (std::vector<std::string>{"beta", "cf", "ft"}));
}

TEST(Model, LeftSignRuleMirrorsGammaAlphaCfFtButNotBeta) {
  const auto m = test::robot5();
  EXPECT_EQ(m.leg("LF").mirror_sign, (std::vector<int>{-1, 1, -1, -1, -1}));
  EXPECT_EQ(m.leg("RF").mirror_sign, (std::vector<int>{1, 1, 1, 1, 1}));
  EXPECT_NEAR(m.leg("LF").attachment.y(), -m.leg("RF").attachment.y(), 1e-15);
}

TEST(Model, RomSetsFromTheSeedTables) {
  const auto m = test::robot5("final");
  const auto& rf = m.leg("RF");
  EXPECT_NEAR(rf.rom[0].min, deg(-52.16), 1e-12);  // table 12, right front gamma
  EXPECT_NEAR(rf.rom[4].max, deg(50), 1e-12);      // right front FT
  const auto& lm = m.leg("LM");
  EXPECT_NEAR(lm.rom[lm.joint_index("cf")].min, deg(-45), 1e-12);
  const auto design = test::robot5();
  EXPECT_EQ(design.rom_set, "design");
  EXPECT_NEAR(design.leg("RF").rom[0].mid(), deg(-32.16), 1e-12);  // table 2's gamma 0 = the inclination
  EXPECT_NE(design.fingerprint, m.fingerprint);  // the ROM set is part of the fingerprint
  EXPECT_THROW(test::robot5("no_such_set"), InputError);
}

TEST(Model, MassesOfTable8AddUpAndTheBodyIsTheRest) {
  const auto m = test::robot5();
  double legs = 0;
  for (const auto& l : m.legs)
    for (const auto& s : l.segments) legs += s.mass;
  EXPECT_NEAR(legs / kLb, 2 * (1.89491 + 2.03038 + 1.55518), 1e-4);
  EXPECT_NEAR(m.total_mass / kLb, 33.0, 1e-12);
  // lb*in^2 -> kg m^2 for the front gamma segment's Ixx.
  const auto& g = m.leg("RF").segments;
  auto it = std::find_if(g.begin(), g.end(), [](const auto& s) { return s.name == "gamma"; });
  ASSERT_NE(it, g.end());
  EXPECT_NEAR(it->inertia(0, 0), 0.622763 * kLb * 0.0254 * 0.0254, 1e-12);
  EXPECT_NEAR(it->inertia(1, 2), it->inertia(2, 1), 0.0);
}

TEST(Model, FingerprintIsStableAndChangesWithGeometry) {
  EXPECT_EQ(test::robot5().fingerprint, test::robot5().fingerprint);
  EXPECT_NE(test::robot5().fingerprint, test::robot5("", {{"robot.legs.rear.attachment", "[-14 in, -5 in, 0 in]"}}).fingerprint);
}

TEST(Model, VectorsThatDisagreeWithTheTableLengthsAreRefusedWithTheirLine) {
  try {
    test::robot5("", {{"robot.legs.middle.coxa_II", "[-3.33 in, -2.744 in, 0 in]"}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("robot.legs.middle.table_lengths[1]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("robot5.yaml:"), std::string::npos) << msg;  // points into the robot file
  }
}

TEST(AngleConventions, Equation46CockroachRobot3) {
  const auto m = test::robot5();
  const auto& rf = m.leg("RF");
  const std::vector<double> q{deg(-30), deg(-50), deg(30), deg(10), deg(0)};
  const auto c = model::from_engine(rf, q, model::AngleConvention::Cockroach);
  EXPECT_NEAR(c[0], deg(-30), 1e-12);        // gamma already from the lateral axis
  EXPECT_NEAR(c[3], deg(10 + 90), 1e-12);    // CF_cockroach = CF_RobotV + 90
  EXPECT_NEAR(c[4], deg(0 - 90), 1e-12);     // FT_cockroach = FT_RobotV - 90
  const auto back = model::to_engine(rf, c, model::AngleConvention::Cockroach);
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(back[i], q[i], 1e-12);
  // Appendix gamma is the joint's rotation from the pre-inclined coxa: the seed's "-32.16".
  const auto a = model::from_engine(rf, q, model::AngleConvention::Appendix);
  EXPECT_NEAR(a[0], deg(-30 + 32.16226), 1e-6);
  // Left legs keep their mirrored signs.
  const auto& lf = m.leg("LF");
  const std::vector<double> ql{deg(30), deg(-50), deg(-30), deg(-10), deg(0)};
  const auto cl = model::from_engine(lf, ql, model::AngleConvention::Cockroach);
  EXPECT_NEAR(cl[3], deg(-100), 1e-12);
  EXPECT_NEAR(cl[4], deg(90), 1e-12);
}

TEST(AngleConventions, YoboticsOffsetsAreTheAppendixConstants) {
  const auto m = test::robot5();
  const std::vector<double> zero5(5, 0.0), zero3(3, 0.0);
  const auto y = model::from_engine(m.leg("RF"), zero5, model::AngleConvention::Yobotics);
  EXPECT_NEAR(y[3], std::atan2(4.045, 3), 1e-12);
  EXPECT_NEAR(y[4], -std::numbers::pi / 2, 1e-12);
  const auto r = model::from_engine(m.leg("RR"), zero3, model::AngleConvention::Yobotics);
  EXPECT_NEAR(r[1], 0.0, 1e-12);  // the rear leg's CF has no offset in the appendix
}

}  // namespace

namespace {

TEST(Model, Robot3FileHasTheCoxaAlongTheLateralAxis) {
  dsl::SourceMap s;
  const auto m = model::compile_model(dsl::load_robot(test::source_dir() / "scenarios/robots/robot3.yaml", {}, &s), "", &s);
  EXPECT_EQ(m.rom_set, "wide");
  EXPECT_NEAR(m.leg("RF").l1.x(), 0.0, 1e-15);
  EXPECT_NEAR(m.leg("RF").coxa_inclination, 0.0, 0.0);
  EXPECT_NE(m.fingerprint, test::robot5().fingerprint);
  EXPECT_EQ(m.joint_count(), 24);
}

}  // namespace
