// The tarsus (seed 9.6): a segment below the tibia, rigid with it. Straight on it is a longer
// tibia to the forward kinematics; bent, the foot sits at the bend's end; the IK's derivatives,
// the segment frames, the generated mesh and the rigid-body model all follow it, and a robot
// without one is unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/errors.h"
#include "ik/leg_derivatives.h"
#include "kinematics/forward.h"
#include "kinematics/segment_frames.h"
#include "mesh/generate.h"
#include "mesh/triangle_mesh.h"
#include "sim/robot_dynamics.h"
#include "test_support.h"

namespace blaberus {
namespace {

using dsl::parse_override;
constexpr double kIn = 0.0254;

std::vector<double> random_pose(const model::LegModel& leg, std::mt19937& rng) {
  std::vector<double> q;
  for (const auto& r : leg.rom) q.push_back(std::uniform_real_distribution<double>(r.min, r.max)(rng));
  return q;
}

model::Model with_tarsus(const std::string& type, const std::string& tarsus) {
  return test::robot5("", {parse_override("robot.legs." + type + ".tarsus=" + tarsus)});
}

TEST(Tarsus, StraightTarsusIsALongerTibiaToTheKinematics) {
  const auto tarsus = with_tarsus("front", "{length: 2 in, mass: 0.05 lb}");
  const auto longer = test::robot5("", {parse_override("robot.legs.front.tibia=7.8in"),
                                        parse_override("robot.legs.front.table_lengths=[4.452 in, 5.036 in, 5.864 in, 7.8 in]")});
  std::mt19937 rng(7);
  for (const char* name : {"RF", "LF"}) {
    const auto& a = tarsus.leg(name);
    const auto& b = longer.leg(name);
    ASSERT_TRUE(a.has_tarsus());
    EXPECT_FALSE(b.has_tarsus());
    for (int k = 0; k < 20; ++k) {
      const auto q = random_pose(a, rng);
      EXPECT_LT((kinematics::forward_kinematics(a, q).body_frame[4] - kinematics::forward_kinematics(b, q).body_frame[4]).norm(), 1e-12);
      EXPECT_LT((kinematics::foot_position(a, q) - kinematics::foot_position(b, q)).norm(), 1e-12);
    }
  }
  // Only the front legs changed.
  const auto base = test::robot5();
  const std::vector<double> q(4, 0.1);
  EXPECT_LT((kinematics::foot_position(tarsus.leg("RM"), q) - kinematics::foot_position(base.leg("RM"), q)).norm(), 1e-15);
  EXPECT_EQ(model::leg_fingerprint(tarsus.leg("RM")), model::leg_fingerprint(base.leg("RM")));
  EXPECT_NE(model::leg_fingerprint(tarsus.leg("RF")), model::leg_fingerprint(base.leg("RF")));
}

TEST(Tarsus, BentTarsusEndsAtItsAngleFromTheTibia) {
  const auto m = with_tarsus("middle", "{length: 1.5 in, angle: 30 deg}");
  std::mt19937 rng(3);
  for (const char* name : {"RM", "LM"}) {
    const auto& leg = m.leg(name);
    for (int k = 0; k < 10; ++k) {
      const auto q = random_pose(leg, rng);
      Eigen::Vector3d ft, tibia_end, foot;
      for (const auto& f : kinematics::segment_frames(leg, q)) {
        if (f.segment == kinematics::Segment::Tibia) ft = f.body_from_segment.translation();
        if (f.segment == kinematics::Segment::Tarsus) tibia_end = f.body_from_segment.translation();
        if (f.segment == kinematics::Segment::Foot) foot = f.body_from_segment.translation();
      }
      const auto fk = kinematics::forward_kinematics(leg, q);
      EXPECT_LT((foot - fk.body_frame[4]).norm(), 1e-12) << name;
      EXPECT_LT((ft - fk.body_frame[3]).norm(), 1e-12) << name;
      EXPECT_NEAR((tibia_end - ft).norm(), leg.l4.norm(), 1e-12) << name;
      EXPECT_NEAR((foot - tibia_end).norm(), 1.5 * kIn, 1e-9) << name;
      const double cos_bend = (tibia_end - ft).normalized().dot((foot - tibia_end).normalized());
      EXPECT_NEAR(std::acos(cos_bend), 30.0 * M_PI / 180, 1e-9) << name;
    }
  }
}

TEST(Tarsus, FootDerivativesFollowTheTarsus) {
  const auto m = with_tarsus("rear", "{length: 2 in, angle: -20 deg}");
  std::mt19937 rng(11);
  for (const char* name : {"RR", "LR"}) {
    const auto& leg = m.leg(name);
    const auto q = random_pose(leg, rng);
    ik::FootDerivatives d;
    ik::foot_derivatives(leg, q, d, false);
    EXPECT_LT((d.p - kinematics::foot_position(leg, q)).norm(), 1e-12);
    for (int j = 0; j < leg.dof(); ++j) {
      auto qp = q, qm = q;
      qp[static_cast<std::size_t>(j)] += 1e-6;
      qm[static_cast<std::size_t>(j)] -= 1e-6;
      const Eigen::Vector3d fd = (kinematics::foot_position(leg, qp) - kinematics::foot_position(leg, qm)) / 2e-6;
      EXPECT_LT((d.J.col(j) - fd).norm(), 1e-7) << name << " joint " << j;
    }
  }
}

TEST(Tarsus, OnlyLegsWithATarsusHaveTheSegmentAndItsMeshReachesTheFoot) {
  const auto m = with_tarsus("front", "{length: 2 in, angle: 15 deg}");
  EXPECT_TRUE(kinematics::has_segment(m.leg("RF"), kinematics::Segment::Tarsus));
  EXPECT_FALSE(kinematics::has_segment(m.leg("RM"), kinematics::Segment::Tarsus));
  for (const auto& f : kinematics::segment_frames(m.leg("RM"), std::vector<double>(4, 0.0)))
    EXPECT_NE(f.segment, kinematics::Segment::Tarsus);
  const auto mesh = mesh::generate_segment(m.leg("RF"), kinematics::Segment::Tarsus);
  ASSERT_FALSE(mesh.empty());
  EXPECT_EQ(mesh::manifold_problems(mesh), "");
  const auto box = mesh.bounds();
  EXPECT_TRUE(box.contains(m.leg("RF").l5)) << "the tarsus mesh runs along l5 in the tibia's frame";
  EXPECT_TRUE(mesh::generate_segment(m.leg("RM"), kinematics::Segment::Tarsus).empty());
}

TEST(Tarsus, TibiaLinkCarriesTheTarsusMassAndTheBodyGivesItUp) {
  const auto base = test::robot5();
  const auto m = with_tarsus("front", "{length: 2 in, mass: 0.1 lb}");
  const auto rd0 = sim::robot_dynamics(base);
  const auto rd = sim::robot_dynamics(m);
  const double tm = 0.1 * 0.45359237;
  EXPECT_NEAR(rd.total_mass(), rd0.total_mass(), 1e-12) << "the robot's total_mass is what the file says";
  EXPECT_NEAR(rd0.body_mass - rd.body_mass, 2 * tm, 1e-12);
  const auto& leg = m.leg("RF");
  const auto& tibia = rd.links[static_cast<std::size_t>(leg.first_joint + leg.dof() - 1)];
  const auto& tibia0 = rd0.links[static_cast<std::size_t>(leg.first_joint + leg.dof() - 1)];
  EXPECT_NEAR(tibia.mass - tibia0.mass, tm, 1e-12);
  EXPECT_NEAR(tibia.tarsus_mass, tm, 1e-12);
  EXPECT_TRUE(tibia.has_tarsus);
  EXPECT_FALSE(tibia0.has_tarsus);
  // The segment still ends at the tibia's end; the body goes on to the foot.
  EXPECT_LT((tibia.end - tibia0.end).norm(), 1e-12);
  EXPECT_NEAR((tibia.tip - tibia.end).norm(), 2 * kIn, 1e-12);
  EXPECT_LT((tibia.tip - rd.feet[0].point).norm(), 1e-12);
  // The joint centre moves toward the tarsus by its share of the mass.
  const Eigen::Vector3d expected = (tibia0.mass * tibia0.com + tm * 0.5 * (tibia.end + tibia.tip)) / tibia.mass;
  EXPECT_LT((tibia.com - expected).norm(), 1e-12);
  EXPECT_GT(tibia.inertia.maxCoeff(), tibia0.inertia.maxCoeff()) << "a longer, heavier body turns harder";
  // Other links untouched.
  EXPECT_NEAR(rd.links[1].mass, rd0.links[1].mass, 1e-15);
}

TEST(Tarsus, BadTarsusIsRefusedAtItsKey) {
  EXPECT_THROW(with_tarsus("front", "{length: -1 in}"), InputError);
  EXPECT_THROW(with_tarsus("front", "{length: 1 in, angle: 120 deg}"), InputError);
  EXPECT_THROW(with_tarsus("front", "{angle: 10 deg}"), InputError);  // length is required
  try {
    with_tarsus("front", "{length: 1 in, colour: red}");
    FAIL() << "an unknown key must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tarsus"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace blaberus
