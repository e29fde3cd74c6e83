// Stance force distribution and the body seen from the stance feet (control/stance_forces.h): the
// plane through the feet gives the height and attitude a tilted body really has; the normal forces
// sum to the demanded force and moments, none below the floor, and every foot force lies inside
// its friction cone, also when a propulsive demand exceeds what friction allows.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "control/stance_forces.h"

namespace blaberus::control {
namespace {

// Six feet on flat ground 0.2 m below a centre of mass at the origin, seen from a body turned by
// Ry(pitch) Rx(roll).
std::vector<Eigen::Vector3d> feet_seen_from(double roll, double pitch) {
  const std::vector<Eigen::Vector3d> world{{0.3, -0.3, -0.2}, {0.0, -0.35, -0.2}, {-0.3, -0.3, -0.2},
                                           {0.3, 0.3, -0.2},  {0.0, 0.35, -0.2},  {-0.3, 0.3, -0.2}};
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
  std::vector<Eigen::Vector3d> body;
  for (const auto& p : world) body.push_back(R.transpose() * p);
  return body;
}

TEST(BodyFromStanceFeet, RecoversHeightRollAndPitch) {
  const std::vector<char> all(6, 1);
  for (const auto& [roll, pitch] : {std::pair{0.0, 0.0}, std::pair{0.1, -0.05}, std::pair{-0.2, 0.15}}) {
    const auto b = body_from_stance_feet(feet_seen_from(roll, pitch), all, Eigen::Vector3d::Zero());
    ASSERT_TRUE(b.valid);
    EXPECT_NEAR(b.height, 0.2, 1e-9);
    EXPECT_NEAR(b.roll, roll, 1e-9);
    EXPECT_NEAR(b.pitch, pitch, 1e-9);
  }
  // A tripod is enough; two feet, or three on a line, are not.
  const std::vector<char> tripod{1, 0, 1, 0, 1, 0};
  EXPECT_TRUE(body_from_stance_feet(feet_seen_from(0.1, 0.1), tripod, Eigen::Vector3d::Zero()).valid);
  const std::vector<char> two{1, 0, 0, 0, 1, 0};
  EXPECT_FALSE(body_from_stance_feet(feet_seen_from(0, 0), two, Eigen::Vector3d::Zero()).valid);
  const std::vector<Eigen::Vector3d> in_line{{0.3, -0.3, -0.2}, {0.0, -0.3, -0.2}, {-0.3, -0.3, -0.2}};
  EXPECT_FALSE(body_from_stance_feet(in_line, std::vector<char>(3, 1), Eigen::Vector3d::Zero()).valid);
}

struct Sums {
  double normal = 0, roll = 0, pitch = 0;
};
Sums sums(const std::vector<Eigen::Vector3d>& feet, const FootForces& f, const Eigen::Vector3d& n) {
  Sums s;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    s.normal += f.force[i].dot(n);
    const Eigen::Vector3d m = feet[i].cross(f.force[i]);
    s.roll += m.x();
    s.pitch += m.y();
  }
  return s;
}

TEST(DistributeForces, SumsToTheWeightAndTheMomentsInsideTheFrictionCones) {
  const auto feet = feet_seen_from(0, 0);
  const Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (const auto& stance : {std::vector<char>(6, 1), std::vector<char>{1, 0, 1, 0, 1, 0}, std::vector<char>{0, 1, 0, 1, 0, 1}}) {
    const auto body = body_from_stance_feet(feet, stance, com);
    ASSERT_TRUE(body.valid);
    WrenchDemand d;
    d.normal_force = 15 * 9.80665;
    d.roll_moment = 3.0;
    d.pitch_moment = -2.0;
    d.tangential = {10.0, 0.0};
    const DistributionSettings s{.friction = 0.6, .min_force = 2.0};
    FootForces f;
    distribute_forces(feet, stance, com, body, d, s, f);
    EXPECT_TRUE(f.met);
    const auto t = sums(feet, f, body.normal);
    EXPECT_NEAR(t.normal, d.normal_force, 1e-6);
    EXPECT_NEAR(t.roll, d.roll_moment, 1e-6);
    EXPECT_NEAR(t.pitch, d.pitch_moment, 1e-6);
    double tangential = 0;
    for (std::size_t i = 0; i < feet.size(); ++i) {
      const double fn = f.force[i].dot(body.normal);
      const double ft = (f.force[i] - fn * body.normal).norm();
      if (!stance[i]) {
        EXPECT_EQ(f.force[i].norm(), 0.0);
        continue;
      }
      EXPECT_GE(fn, s.min_force - 1e-9);
      EXPECT_LE(ft, s.friction * fn + 1e-9);
      tangential += f.force[i].x();
    }
    EXPECT_NEAR(tangential, 10.0, 1e-6);
  }
}

TEST(DistributeForces, CutsAPushBeyondFrictionToTheConeAndHoldsTheFloor) {
  const auto feet = feet_seen_from(0, 0);
  const std::vector<char> all(6, 1);
  const auto body = body_from_stance_feet(feet, all, Eigen::Vector3d::Zero());
  WrenchDemand d;
  d.normal_force = 100;
  d.tangential = {200.0, 0.0};  // more than mu * 100 N
  d.roll_moment = 60;           // would pull the right feet up
  FootForces f;
  distribute_forces(feet, all, Eigen::Vector3d::Zero(), body, d, {.friction = 0.6, .min_force = 2.0}, f);
  EXPECT_FALSE(f.met);
  for (const auto& fi : f.force) {
    const double fn = fi.dot(body.normal);
    EXPECT_GE(fn, 2.0 - 1e-9);
    EXPECT_LE((fi - fn * body.normal).norm(), 0.6 * fn + 1e-9);
  }
}

}  // namespace
}  // namespace blaberus::control
