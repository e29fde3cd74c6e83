// The Modified Moore-Penrose solver: exact on reachable targets, weighted toward mid-range,
// clear statuses elsewhere.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <random>

#include "common/errors.h"
#include "ik/mmp.h"
#include "kinematics/forward.h"
#include "test_support.h"

namespace blaberus {
namespace {

constexpr double kIn = 0.0254;

std::vector<double> random_pose_in_rom(const model::LegModel& leg, std::mt19937& rng) {
  std::vector<double> q;
  for (const auto& r : leg.rom) q.push_back(std::uniform_real_distribution<double>(r.min, r.max)(rng));
  return q;
}

// Weighted distance from mid-range, the quantity the MMP method minimises.
double strain(const model::LegModel& leg, const ik::JointVector& q) {
  const ik::JointVector k = ik::joint_stiffness(leg, {});
  const ik::JointVector d = q - ik::mid_range(leg);
  return d.dot(k.cwiseProduct(d));
}

TEST(IkMmp, ReachesRandomReachableTargetsOfEveryLeg) {
  const auto m = test::robot5();
  std::mt19937 rng(11);
  for (const auto& leg : m.legs) {
    int on_target = 0, total = 0;
    for (int t = 0; t < 200; ++t) {
      const auto q = random_pose_in_rom(leg, rng);
      const Eigen::Vector3d p = kinematics::foot_position(leg, q);
      const auto r = ik::solve_ik_mmp(leg, p);
      ++total;
      ASSERT_TRUE(r.q.allFinite());
      if (r.on_target()) {
        ++on_target;
        EXPECT_LT((kinematics::foot_position(leg, ik::as_span(r.q)) - p).norm(), 1e-6 * kIn) << leg.name;
      }
    }
    std::printf("%s: %d of %d random reachable targets solved on target\n", leg.name.c_str(), on_target, total);
    EXPECT_GE(on_target, total * 95 / 100) << leg.name;
  }
}

// The plain Moore-Penrose pseudoinverse integrated along the same straight path: the
// unweighted baseline the seed's method improves on.
ik::JointVector solve_pinv(const model::LegModel& leg, const Eigen::Vector3d& target) {
  ik::JointVector q = ik::mid_range(leg);
  const Eigen::Vector3d from = kinematics::foot_position(leg, ik::as_span(q));
  ik::FootDerivatives d;
  for (int s = 1; s <= 200; ++s) {
    const Eigen::Vector3d goal = from + (target - from) * (s / 200.0);
    for (int it = 0; it < (s == 200 ? 20 : 1); ++it) {
      ik::foot_derivatives(leg, ik::as_span(q), d, false);
      const Eigen::MatrixXd j = d.J;
      q += Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(j).solve(goal - d.p);
    }
  }
  return q;
}

TEST(IkMmp, StaysCloserToMidRangeThanTheUnweightedPseudoinverse) {
  const auto m = test::robot5();
  std::mt19937 rng(5);
  for (const char* name : {"RF", "RM"}) {
    const auto& leg = m.leg(name);
    int closer = 0, total = 0;
    double sum_mmp = 0, sum_pinv = 0;
    for (int t = 0; t < 50; ++t) {
      const auto q = random_pose_in_rom(leg, rng);
      const Eigen::Vector3d p = kinematics::foot_position(leg, q);
      const auto r = ik::solve_ik_mmp(leg, p);
      const ik::JointVector qp = solve_pinv(leg, p);
      if (!r.on_target() || (kinematics::foot_position(leg, ik::as_span(qp)) - p).norm() > 1e-6 * kIn) continue;
      ++total;
      sum_mmp += strain(leg, r.q);
      sum_pinv += strain(leg, qp);
      if (strain(leg, r.q) <= strain(leg, qp) + 1e-12) ++closer;
    }
    std::printf("%s: MMP closer to mid-range on %d of %d targets; mean strain %.4f (MMP) vs %.4f (pinv)\n", name, closer,
                total, sum_mmp / total, sum_pinv / total);
    EXPECT_GE(total, 45);
    EXPECT_GE(closer, total * 9 / 10) << name;
    EXPECT_LT(sum_mmp, 0.8 * sum_pinv) << name;
  }
}

TEST(IkMmp, SatisfiesTheEquilibriumOfEquation9) {
  const auto m = test::robot5();
  const auto& leg = m.leg("RF");
  const auto r = ik::solve_ik_mmp(leg, Eigen::Vector3d(4 * kIn, -10 * kIn, -8.8125 * kIn));
  ASSERT_TRUE(r.on_target());
  ik::FootDerivatives d;
  ik::foot_derivatives(leg, ik::as_span(r.q), d, false);
  const ik::JointVector k = ik::joint_stiffness(leg, {});
  const ik::JointVector residual = k.cwiseProduct(r.q - ik::mid_range(leg)) - d.J.transpose() * r.force;
  EXPECT_LT(residual.norm(), 1e-8);
}

TEST(IkMmp, WarmStartAlongAPathGivesTheColdSolution) {
  const auto m = test::robot5();
  for (const char* name : {"RF", "RM", "RR", "LM"}) {
    const auto& leg = m.leg(name);
    const bool left = leg.side == model::Side::Left;
    const Eigen::Vector3d a = leg.type == "front"  ? Eigen::Vector3d(0, -10, -8.8125)
                              : leg.type == "middle" ? Eigen::Vector3d(-1, -12, -8)
                                                     : Eigen::Vector3d(-10, -10, -8);
    ik::JointVector prev = ik::solve_ik_mmp(leg, a * kIn * 1.0).q;
    for (int s = 1; s <= 40; ++s) {
      Eigen::Vector3d p = (a + Eigen::Vector3d(-0.1 * s, 0, 0.02 * s)) * kIn;
      if (left) p.y() = -p.y();
      const auto warm = ik::solve_ik_mmp_from(leg, p, ik::as_span(prev));
      const auto cold = ik::solve_ik_mmp(leg, p);
      ASSERT_TRUE(warm.on_target()) << name << " step " << s;
      ASSERT_TRUE(cold.on_target()) << name << " step " << s;
      EXPECT_LT((warm.q - cold.q).norm(), 1e-6) << name << " step " << s;
      prev = warm.q;
    }
  }
}

TEST(IkMmp, FarTargetIsUnreachableWithTheClosestPoseInsideTheRom) {
  const auto m = test::robot5();
  for (const auto& leg : m.legs) {
    const Eigen::Vector3d target(0, (leg.side == model::Side::Left ? 30 : -30) * kIn, -5 * kIn);
    const auto r = ik::solve_ik_mmp(leg, target);
    EXPECT_EQ(r.status, ik::IkStatus::Unreachable) << leg.name;
    ASSERT_TRUE(r.q.allFinite());
    EXPECT_EQ(r.rom_excess, 0.0) << leg.name;
    const ik::JointVector mid = ik::mid_range(leg);
    EXPECT_LT(r.error, (kinematics::foot_position(leg, ik::as_span(mid)) - target).norm()) << leg.name;
    EXPECT_NEAR(r.error, (r.foot - target).norm(), 1e-12);
  }
}

TEST(IkMmp, StretchedLegIsSingular) {
  const auto m = test::robot5();
  auto leg = m.leg("RR");
  leg.rom[2] = {0.0, 100.0 * M_PI / 180.0};  // let FT reach the stretched pose, tibia in line with the femur
  const std::vector<double> q{-0.1, 0.3, M_PI / 2};
  const Eigen::Vector3d p = kinematics::foot_position(leg, q);
  ik::FootDerivatives d;
  ik::foot_derivatives(leg, q, d, false);
  ASSERT_LT(Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(d.J)).singularValues()(2), 1e-9);
  const auto r = ik::solve_ik_mmp(leg, p);
  EXPECT_EQ(r.status, ik::IkStatus::Singular) << ik::status_name(r.status) << " error " << r.error / kIn << " in";
  EXPECT_TRUE(r.q.allFinite());
  EXPECT_LT(r.error, 1e-3 * kIn);
}

TEST(IkMmp, OutOfRomSolutionIsFlaggedWithTheWorstJoint) {
  const auto m = test::robot5();
  auto leg = m.leg("RR");
  // A pose with FT 20 deg beyond its limit: the only solution the 3-joint leg has.
  std::vector<double> q{leg.rom[0].mid(), leg.rom[1].mid(), leg.rom[2].max + 20.0 * M_PI / 180.0};
  const auto r = ik::solve_ik_mmp(leg, kinematics::foot_position(leg, q));
  EXPECT_EQ(r.status, ik::IkStatus::OutOfRom);
  EXPECT_EQ(r.worst_joint, 2);
  EXPECT_NEAR(r.rom_excess, 20.0 * M_PI / 180.0, 1e-6);
}

TEST(IkMmp, RefusesNonFiniteTargetsAndBadStiffness) {
  const auto m = test::robot5();
  EXPECT_THROW(ik::solve_ik_mmp(m.leg("RF"), Eigen::Vector3d(NAN, 0, 0)), InputError);
  ik::MmpOptions o;
  o.stiffness = {1, 1, 1};
  EXPECT_THROW(ik::solve_ik_mmp(m.leg("RF"), Eigen::Vector3d(0, -0.25, -0.2), o), InputError);
  o.stiffness = {1, 1, 1, 1, -1};
  EXPECT_THROW(ik::solve_ik_mmp(m.leg("RF"), Eigen::Vector3d(0, -0.25, -0.2), o), InputError);
}

}  // namespace
}  // namespace blaberus
