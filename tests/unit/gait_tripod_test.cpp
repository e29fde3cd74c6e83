// Foot paths (equation 31 and the seed's section-3.5.1 paths as defaults) and the pre-planned
// tripod's exact phase relations.
#include <gtest/gtest.h>

#include <cmath>

#include "gait/tripod.h"
#include "gait_support.h"

namespace blaberus {
namespace {

constexpr double kIn = 0.0254;

TEST(FootPath, DefaultsReproduceTheSeedsValidationParabolas) {
  const auto m = test::robot5();
  const auto paths = test::default_paths(m);
  // Front: z = -(1/4)x^2 + 2x - 8.8125 in the plane y = -10 (RF); LF mirrors y.
  for (double x : {0.0, 1.5, 4.0, 7.25}) {
    const Eigen::Vector3d p = paths[0].swing_point(x * kIn, paths[0].pep);
    EXPECT_NEAR(p.z() / kIn, -0.25 * x * x + 2 * x - 8.8125, 1e-12);
    EXPECT_NEAR(p.y() / kIn, -10.0, 1e-12);
  }
  EXPECT_NEAR(paths[3].y / kIn, 10.0, 1e-12);
  // Middle: z = -(1/8)x^2 - (5/4)x - 73/8; rear: z = -(1/2)x^2 - 12x - 78.
  for (double x : {-9.0, -6.5, -1.0}) EXPECT_NEAR(paths[1].swing_point(x * kIn, paths[1].pep).z() / kIn, -x * x / 8 - 1.25 * x - 73.0 / 8, 1e-12);
  for (double x : {-14.0, -12.0, -10.5}) EXPECT_NEAR(paths[2].swing_point(x * kIn, paths[2].pep).z() / kIn, -x * x / 2 - 12 * x - 78, 1e-12);
  EXPECT_NEAR(paths[0].stroke() / kIn, 8.0, 1e-12);
  EXPECT_NEAR(paths[2].stroke() / kIn, 4.0, 1e-12);
}

TEST(FootPath, SwingFromAShiftedPepStillPeaksMidwayAtZmax) {
  gait::FootPath p{8 * kIn, 0, -8 * kIn, -5 * kIn, -10 * kIn, 0.5 * kIn};
  const double start = -1 * kIn;
  const Eigen::Vector3d mid = p.swing_point(0.5 * (start + p.aep), start);
  EXPECT_NEAR(mid.z(), p.zmax, 1e-12);
  EXPECT_NEAR(mid.y(), p.y - p.bulge, 1e-12);  // outward = more negative y on a right leg
  EXPECT_NEAR(p.swing_point(start, start).z(), p.ground, 1e-12);
  EXPECT_NEAR(p.swing_point(p.aep, start).y(), p.y, 1e-12);
}

TEST(Tripod, LiftOffsFollowTheTripodExactly) {
  const auto m = test::robot5();
  gait::TripodGait g(test::default_paths(m), 1.2, 0.5);
  test::run_ideal(g, 6.0);
  // RF, RR, LM lift off at 0.6 + 1.2 k; RM, LF, LR at 1.2 k (k >= 1); within one control tick.
  for (int leg = 0; leg < 6; ++leg) {
    const auto lo = analysis::liftoffs(g.events(), leg);
    const double first = gait::TripodGait::offset(leg) == 0.0 ? 0.6 : 1.2;
    ASSERT_GE(lo.size(), 4u) << leg;
    for (std::size_t k = 0; k < lo.size(); ++k) EXPECT_NEAR(lo[k], first + 1.2 * static_cast<double>(k), 1e-3 + 1e-9) << leg;
  }
  const auto gm = analysis::gait_metrics(g.events(), 6, 0.01, 6.0);
  EXPECT_TRUE(gm.settled);
  EXPECT_EQ(gm.settle_cycle, 0);
  for (int leg = 0; leg < 6; ++leg) {
    EXPECT_NEAR(gm.legs[static_cast<std::size_t>(leg)].period, 1.2, 1e-9);
    EXPECT_NEAR(gm.legs[static_cast<std::size_t>(leg)].duty_factor, 0.5, 2e-3);
    EXPECT_NEAR(gm.legs[static_cast<std::size_t>(leg)].phase_lag, analysis::tripod_phase(leg), 1e-3);
  }
  // Each leg covers its own stroke in the 0.6 s stance: the rear legs 4 in, the others 8 in.
  EXPECT_NEAR(gm.legs[2].stance_length / kIn, 4.0, 0.03);
  EXPECT_NEAR(gm.legs[0].stance_length / kIn, 8.0, 0.03);
}

TEST(Tripod, StanceFractionSetsTheDutyFactor) {
  const auto m = test::robot5();
  gait::TripodGait g(test::default_paths(m), 1.0, 0.7);
  test::run_ideal(g, 5.0);
  const auto gm = analysis::gait_metrics(g.events(), 6, 0.01, 5.0);
  for (const auto& l : gm.legs) EXPECT_NEAR(l.duty_factor, 0.7, 2e-3);
}

}  // namespace
}  // namespace blaberus
