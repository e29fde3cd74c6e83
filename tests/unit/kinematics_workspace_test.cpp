// Workspace sweeps of the right legs over the seed's chapter 3 ranges of motion, against what
// chapter 3 states. Where the seed's numbers and its own equations disagree, the model follows
// the equations (the appendix code), and the assertion says by how much.
#include <gtest/gtest.h>

#include "kinematics/workspace.h"
#include "test_support.h"

using namespace blaberus;

namespace {

constexpr double kIn = 0.0254;

struct Cloud {
  kinematics::Extents ext;
  std::vector<model::Vector3d> points;
};

Cloud sweep(const model::LegModel& leg, int n) {
  Cloud c;
  kinematics::sweep(leg, {n, {}}, [&](const kinematics::WorkspaceSample& s) {
    c.ext.add(s.foot);
    c.points.push_back(s.foot);
  });
  return c;
}

// Seed 3.1.1: "x approximately -8 to 10 in, y approximately -6 to -14 in, z from -11.5 to -2 in".
// Equation 3 over table 2's ranges gives x -9.3..13.4, y -15.2..-3.7, z -12.1..+2.4 in: the
// same shape, about 1-3 in wider at the extremes. The seed's z = -2 in ceiling is not reachable
// as a bound from its equations: with gamma = -52.16 deg (table 2's -20), beta = -70 deg, alpha = 45 deg,
// CF = 50 deg, FT = 30 deg the foot is at z = +2.4 in. We follow the equations; the README's results table shows both.
TEST(Workspace, RightFrontExtentsAgainstChapter3) {
  const auto m = test::robot5();
  const auto c = sweep(m.leg("RF"), 9);
  EXPECT_NEAR(c.ext.min.x() / kIn, -8.0, 1.5);
  EXPECT_NEAR(c.ext.max.x() / kIn, 10.0, 3.5);
  EXPECT_NEAR(c.ext.min.y() / kIn, -14.0, 1.5);
  EXPECT_NEAR(c.ext.max.y() / kIn, -6.0, 2.5);
  EXPECT_NEAR(c.ext.min.z() / kIn, -11.5, 1.0);
  EXPECT_NEAR(c.ext.max.z() / kIn, 2.39, 0.1);  // the equations' value, not the seed's -2
  // The sampled extreme is the corner pose named above.
  const std::vector<double> corner{-52.16 * M_PI / 180, -70 * M_PI / 180, 45 * M_PI / 180, 50 * M_PI / 180, 30 * M_PI / 180};
  EXPECT_NEAR(kinematics::foot_position(m.leg("RF"), corner).z() / kIn, 2.39, 0.01);
}

// Seed 3.1.3: "At z = -8 in, the rear leg has a maximum stance length of 4 inches (between -14
// and -10)", in the y = -10 in foot-path plane. The equations give x -14.0 .. -10.5 there.
TEST(Workspace, RearStanceLengthAtZMinus8) {
  const auto m = test::robot5();
  const auto c = sweep(m.leg("RR"), 41);
  const auto s = kinematics::slice_x_extent(c.points, -8 * kIn, -10 * kIn, 0.25 * kIn);
  ASSERT_GT(s.points, 10u);
  EXPECT_NEAR(s.x_min / kIn, -14.0, 0.3);
  EXPECT_NEAR(s.x_max / kIn, -10.0, 0.8);
  EXPECT_NEAR((s.x_max - s.x_min) / kIn, 4.0, 0.8);
}

TEST(Workspace, MiddleLegLiesBehindAndBelowItsBcJoint) {
  const auto m = test::robot5();
  const auto c = sweep(m.leg("RM"), 9);
  EXPECT_LT(c.ext.max.z(), 0.0);  // the middle foot never rises above its BC joint
  EXPECT_LT(c.ext.max.y(), 0.0);  // and stays on the right
  // The seed's middle validation path (y = -12 in, x -9..-1 in, z down to -9.125 in) lies inside.
  EXPECT_LT(c.ext.min.x() / kIn, -9.0);
  EXPECT_GT(c.ext.max.x() / kIn, -1.0);
}

TEST(Workspace, SweepCoversTheGridInOrderWithEndsIncluded) {
  const auto m = test::robot5();
  const auto& leg = m.leg("RR");
  kinematics::SweepOptions opt{3, {{"ft", 5}}};
  EXPECT_EQ(kinematics::sweep_size(leg, opt), 3u * 3u * 5u);
  std::vector<std::vector<double>> seen;
  kinematics::sweep(leg, opt, [&](const kinematics::WorkspaceSample& s) { seen.push_back(s.q); });
  ASSERT_EQ(seen.size(), 45u);
  EXPECT_DOUBLE_EQ(seen.front()[0], leg.rom[0].min);
  EXPECT_DOUBLE_EQ(seen.back()[2], leg.rom[2].max);
  EXPECT_DOUBLE_EQ(seen[1][2], leg.rom[2].min + (leg.rom[2].max - leg.rom[2].min) / 4);  // last joint fastest
}

TEST(Workspace, ReachableGridContainsSweptPointsAndNotFarOnes) {
  const auto m = test::robot5();
  const auto c = sweep(m.leg("RF"), 7);
  kinematics::ReachableGrid g(0.25 * kIn);
  for (const auto& p : c.points) g.add(p);
  for (std::size_t i = 0; i < c.points.size(); i += 97) EXPECT_TRUE(g.contains(c.points[i]));
  EXPECT_FALSE(g.contains({0, 0, 0}));                // the BC joint itself
  EXPECT_FALSE(g.contains({0, 0.5, -0.3}));           // the left side of the body
  EXPECT_LT(g.size(), c.points.size());
}

}  // namespace
