// Where Robot V's weight sits (issue: the centre of mass over the rear legs): the shipped robot
// file puts the whole robot's centre of mass over the rear BC joints and 3.6875 in above the BC
// joints' plane in the standing pose (seed ch. 1, 3.5.1), and body.com at the origin does not;
// standing on Bullet, the total foot load and the centre of pressure agree with inverse statics
// to 2 %; the support margin of a polygon against hand-worked answers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/static_balance.h"
#include "test_support.h"

namespace blaberus {
namespace {

constexpr double kRearBcX = -13.0;       // [in] robot5.yaml's rear attachment
constexpr double kComAboveBc = 3.6875;   // [in] seed 3.5.1

nlohmann::json standing(const std::string& name, const std::string& sets) {
  const auto dir = test::fresh_temp_dir(name);
  const auto r = test::run_cli("run scenarios/standing.yaml --set walking.duration=3s --set walking.settle=1s --set render.at=[] " + sets +
                               " --quiet --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "walking_metrics.json");
  auto m = nlohmann::json::parse(in, nullptr, false);
  std::filesystem::remove_all(dir);
  return m;
}

TEST(SeedBalance, TheRobotsCentreOfMassIsOverTheRearBcJointsAndStandingAgreesWithInverseStatics) {
  const auto m = standing("balance", "");
  ASSERT_TRUE(m.is_object());
  const auto& com = m["balance"]["robot_com_body_in"];
  EXPECT_NEAR(com[0].get<double>(), kRearBcX, 0.05) << "over the rear BC joints";
  EXPECT_NEAR(com[1].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(com[2].get<double>(), kComAboveBc, 0.05) << "above the BC joints' plane";
  for (const auto& t : m["balance"]["tripod_stability_margins"]) EXPECT_GT(t["margin_in"].get<double>(), 1.0) << t;

  const auto& b = m["standing_balance"];
  ASSERT_TRUE(b.is_object()) << m.dump();
  EXPECT_LT(std::abs(b["total"]["relative_gap"].get<double>()), 0.02) << b["total"];
  EXPECT_LT(b["centre_of_pressure"]["gap_share_of_body_length"].get<double>(), 0.02) << b["centre_of_pressure"];
  EXPECT_TRUE(b["agree"].get<bool>());
  ASSERT_EQ(b["legs"].size(), 6u);
  double shares = 0;
  for (const auto& l : b["legs"]) shares += l["inverse_statics_share"].get<double>();
  EXPECT_NEAR(shares, 1.0, 1e-9);
  // The rear feet carry the most (the weight sits over them), the front ones the least.
  const auto share = [&](int i) { return b["legs"][static_cast<std::size_t>(i)]["inverse_statics_share"].get<double>(); };
  EXPECT_GT(share(2), share(1));
  EXPECT_GT(share(1), share(0));
}

TEST(SeedBalance, ABodyCentreOfMassAtTheOriginPutsTheRobotsOverTheMiddleLegs) {
  // The control: what the robot file had before body.com. The test above would fail on it.
  const auto m = standing("origin", "--set \"robot.body.com=[0 in, 0 in, 0 in]\"");
  ASSERT_TRUE(m.is_object());
  const auto& com = m["balance"]["robot_com_body_in"];
  EXPECT_GT(std::abs(com[0].get<double>() - kRearBcX), 10.0) << com;
  EXPECT_GT(std::abs(com[2].get<double>() - kComAboveBc), 3.0) << com;
}

TEST(StaticBalance, SupportMarginIsTheSignedDistanceToTheHullsNearestEdge) {
  using V = Eigen::Vector2d;
  // A 2 x 2 square given as five points in no order (one inside, ignored by the hull).
  const std::vector<V> square{{1, -1}, {-1, 1}, {0.2, 0.1}, {-1, -1}, {1, 1}};
  EXPECT_NEAR(sim::support_margin(square, V(0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(sim::support_margin(square, V(0.5, 0.2)), 0.5, 1e-12);
  EXPECT_NEAR(sim::support_margin(square, V(3, 0)), -2.0, 1e-12) << "outside: minus the distance to the nearest edge";
  // A tripod's triangle (0,0), (3,0), (0,3): its centroid lies 1 from the short edges, 0.71 from the long one.
  const std::vector<V> tri{{0, 0}, {3, 0}, {0, 3}};
  EXPECT_NEAR(sim::support_margin(tri, V(1, 1)), std::sqrt(0.5), 1e-12) << "nearest: the long edge x + y = 3";
  EXPECT_TRUE(std::isinf(sim::support_margin({{0, 0}, {1, 0}}, V(0.5, 0))));
  EXPECT_LT(sim::support_margin({{0, 0}, {1, 0}}, V(0.5, 0)), 0.0);
}

TEST(StaticBalance, SupportMarginOfSixFeetByHand) {
  using V = Eigen::Vector2d;
  // A hexapod's six feet: (10, 5), (0, 8), (-10, 5) on the left, mirrored on the right.
  const std::vector<V> six{{10, 5}, {0, 8}, {-10, 5}, {-10, -5}, {0, -8}, {10, -5}};
  // (-6, 0): 4 from the rear edge x = -10; the rear-left edge through (0, 8) and (-10, 5) has the
  // normal (3, -10) / sqrt(109) and lies (3 * -6 - 10 * (0 - 8)) / sqrt(109) = 5.94 away.
  EXPECT_NEAR(sim::support_margin(six, V(-6, 0)), 4.0, 1e-12);
  // (-6, 5): that edge is now the nearest, (3 * -6 - 10 * (5 - 8)) / sqrt(109) = 12 / sqrt(109) = 1.149.
  EXPECT_NEAR(sim::support_margin(six, V(-6, 5)), 12 / std::sqrt(109.0), 1e-12);
  // Middle feet on the line of the others (a rectangle 20 x 10): they add no edge.
  const std::vector<V> rect{{10, 5}, {0, 5}, {-10, 5}, {-10, -5}, {0, -5}, {10, -5}};
  EXPECT_NEAR(sim::support_margin(rect, V(0, 0)), 5.0, 1e-12);
  EXPECT_NEAR(sim::support_margin(rect, V(-8, 1)), 2.0, 1e-12);
  // Outside, beyond a corner: minus the distance to that corner, |(13, 9) - (10, 5)| = 5.
  EXPECT_NEAR(sim::support_margin(rect, V(13, 9)), -5.0, 1e-12);
}

}  // namespace
}  // namespace blaberus
