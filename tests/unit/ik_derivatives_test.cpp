// The exact Jacobian and second derivatives of the foot position against central differences.
#include <gtest/gtest.h>

#include <random>

#include "ik/leg_derivatives.h"
#include "kinematics/forward.h"
#include "test_support.h"

namespace blaberus {
namespace {

std::vector<double> random_pose(const model::LegModel& leg, std::mt19937& rng) {
  std::vector<double> q;
  for (const auto& r : leg.rom) q.push_back(std::uniform_real_distribution<double>(r.min - 0.2, r.max + 0.2)(rng));
  return q;
}

TEST(IkDerivatives, JacobianAndHessianMatchFiniteDifferencesOnEveryLeg) {
  const auto m = test::robot5();
  std::mt19937 rng(7);
  const double h = 1e-5;
  for (const auto& leg : m.legs) {
    for (int trial = 0; trial < 20; ++trial) {
      auto q = random_pose(leg, rng);
      ik::FootDerivatives d;
      ik::foot_derivatives(leg, q, d);
      EXPECT_LT((d.p - kinematics::foot_position(leg, q)).norm(), 1e-14) << leg.name;
      for (int i = 0; i < leg.dof(); ++i) {
        auto qp = q, qm = q;
        qp[static_cast<std::size_t>(i)] += h;
        qm[static_cast<std::size_t>(i)] -= h;
        const Eigen::Vector3d fd = (kinematics::foot_position(leg, qp) - kinematics::foot_position(leg, qm)) / (2 * h);
        EXPECT_LT((fd - d.J.col(i)).norm(), 1e-9) << leg.name << " joint " << leg.joints[static_cast<std::size_t>(i)];
        ik::FootDerivatives dp, dm;
        ik::foot_derivatives(leg, qp, dp);
        ik::foot_derivatives(leg, qm, dm);
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < leg.dof(); ++l) {
            const double fd2 = (dp.J(k, l) - dm.J(k, l)) / (2 * h);
            EXPECT_NEAR(fd2, d.H[static_cast<std::size_t>(k)](i, l), 1e-8) << leg.name << " k=" << k << " i=" << i << " l=" << l;
          }
      }
    }
  }
}

TEST(IkDerivatives, LeftLegDerivativesMirrorTheRightLeg) {
  const auto m = test::robot5();
  const auto& rf = m.leg("RF");
  const auto& lf = m.leg("LF");
  std::vector<double> q{-0.5, -0.6, 0.9, 0.3, 0.1};
  std::vector<double> ql(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) ql[i] = rf.mirror_sign[i] * lf.mirror_sign[i] * q[i];
  ik::FootDerivatives dr, dl;
  ik::foot_derivatives(rf, q, dr);
  ik::foot_derivatives(lf, ql, dl);
  EXPECT_NEAR(dl.p.y(), -dr.p.y(), 1e-14);
  for (int i = 0; i < 5; ++i) {
    const double s = lf.mirror_sign[static_cast<std::size_t>(i)];
    EXPECT_NEAR(dl.J(0, i), s * dr.J(0, i), 1e-12);
    EXPECT_NEAR(dl.J(1, i), -s * dr.J(1, i), 1e-12);
    EXPECT_NEAR(dl.J(2, i), s * dr.J(2, i), 1e-12);
  }
}

}  // namespace
}  // namespace blaberus
