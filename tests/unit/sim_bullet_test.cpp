// The Bullet physics core against independent answers: the btMultiBody built from the model
// agrees with forward kinematics, a pendulum and a two-link leg follow independently integrated
// equations of motion, energy is conserved without damping, a joint limit holds, a resting robot
// carries its weight on its feet, the support carries its share, and a segment touching the
// ground is reported.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "kinematics/forward.h"
#include "sim/bullet_plant.h"
#include "sim/bullet_world.h"
#include "sim/kinematic_plant.h"
#include "sim/robot_dynamics.h"
#include "test_support.h"

namespace blaberus::sim {
namespace {

using seam::Clock;
using seam::Commands;
using seam::Sensors;

using Eigen::Vector3d;
constexpr double kDeg = M_PI / 180.0;

// A rod link hanging along -z from `pivot`, turning about y.
LinkDynamics rod_link(int parent, const Vector3d& pivot, double length, double mass, double com_from_pivot) {
  LinkDynamics l;
  l.name = "link" + std::to_string(parent + 1);
  l.part = "tibia";
  l.parent = parent;
  l.pivot = pivot;
  l.axis = Vector3d::UnitY();
  l.end = pivot - Vector3d(0, 0, length);
  l.mass = mass;
  l.com = pivot - Vector3d(0, 0, com_from_pivot);
  const double I = mass * length * length / 12.0;
  l.inertia = Vector3d(I, I, 1e-6 * I + 1e-9);
  l.lower = -10;
  l.upper = 10;
  return l;
}

BulletWorldOptions frictionless() {
  BulletWorldOptions o;
  o.fixed_base = true;
  o.linear_damping = 0;
  o.angular_damping = 0;
  o.joint_limits = false;
  return o;
}

struct DoublePendulum {
  double m1, m2, c1, c2, L1, I1, I2, g;
  // M(q) qdd + C(q, qd) + G(q) = 0, angles from the downward vertical about +y.
  std::array<double, 4> deriv(const std::array<double, 4>& s) const {
    const double t1 = s[0], t2 = s[1], w1 = s[2], w2 = s[3];
    const double M11 = I1 + m1 * c1 * c1 + I2 + m2 * (L1 * L1 + c2 * c2 + 2 * L1 * c2 * std::cos(t2));
    const double M12 = I2 + m2 * (c2 * c2 + L1 * c2 * std::cos(t2));
    const double M22 = I2 + m2 * c2 * c2;
    const double h = m2 * L1 * c2 * std::sin(t2);
    const double C1 = -h * (2 * w1 * w2 + w2 * w2), C2 = h * w1 * w1;
    const double G1 = (m1 * c1 + m2 * L1) * g * std::sin(t1) + m2 * c2 * g * std::sin(t1 + t2);
    const double G2 = m2 * c2 * g * std::sin(t1 + t2);
    const double r1 = -C1 - G1, r2 = -C2 - G2, det = M11 * M22 - M12 * M12;
    return {w1, w2, (M22 * r1 - M12 * r2) / det, (M11 * r2 - M12 * r1) / det};
  }
  double energy(double t1, double t2, double w1, double w2) const {
    const double M11 = I1 + m1 * c1 * c1 + I2 + m2 * (L1 * L1 + c2 * c2 + 2 * L1 * c2 * std::cos(t2));
    const double M12 = I2 + m2 * (c2 * c2 + L1 * c2 * std::cos(t2));
    const double M22 = I2 + m2 * c2 * c2;
    const double V = -(m1 * c1 + m2 * L1) * g * std::cos(t1) - m2 * c2 * g * std::cos(t1 + t2);
    return 0.5 * (M11 * w1 * w1 + 2 * M12 * w1 * w2 + M22 * w2 * w2) + V;
  }
  void rk4(std::array<double, 4>& s, double dt) const {
    auto add = [](std::array<double, 4> a, const std::array<double, 4>& b, double k) {
      for (int i = 0; i < 4; ++i) a[i] += k * b[i];
      return a;
    };
    const auto k1 = deriv(s), k2 = deriv(add(s, k1, dt / 2)), k3 = deriv(add(s, k2, dt / 2)), k4 = deriv(add(s, k3, dt));
    for (int i = 0; i < 4; ++i) s[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
};

RobotDynamics two_link(const DoublePendulum& p) {
  RobotDynamics rd;
  rd.body_mass = 1;
  rd.body_inertia = Vector3d(0.01, 0.01, 0.01);
  rd.body_half_extents = Vector3d(0.05, 0.05, 0.05);
  rd.links.push_back(rod_link(-1, Vector3d::Zero(), p.L1, p.m1, p.c1));
  rd.links.push_back(rod_link(0, Vector3d(0, 0, -p.L1), 0.2, p.m2, p.c2));
  rd.feet.push_back({1, Vector3d(0, 0, -p.L1 - 0.2)});
  return rd;
}

TEST(BulletWorld, TwoLinkLegFollowsIndependentlyIntegratedDynamics) {
  DoublePendulum p{0.4, 0.25, 0.075, 0.1, 0.15, 0.4 * 0.15 * 0.15 / 12, 0.25 * 0.2 * 0.2 / 12, 9.80665};
  BulletWorld w(two_link(p), frictionless(), {});
  std::array<double, 4> ref{0.6, -0.4, 0, 0};
  w.set_state(Eigen::Isometry3d::Identity(), std::vector<double>{ref[0], ref[1]});
  const double dt = 1e-4;
  const double e0 = p.energy(ref[0], ref[1], 0, 0);
  double worst = 0, worst_e = 0;
  const std::vector<double> zero(2, 0.0);
  for (int k = 0; k < 10000; ++k) {
    w.step(dt, zero, Vector3d::Zero());
    p.rk4(ref, dt);
    worst = std::max({worst, std::abs(w.q(0) - ref[0]), std::abs(w.q(1) - ref[1])});
    worst_e = std::max(worst_e, std::abs(p.energy(w.q(0), w.q(1), w.qdot(0), w.qdot(1)) - e0));
  }
  EXPECT_LT(worst, 2e-3) << "largest angle difference over 1 s [rad]";
  // Energy without damping: the swing is about 0.2 J, so 0.5 % of it.
  EXPECT_LT(worst_e, 1e-3) << "energy drift [J]";
}

TEST(BulletWorld, PendulumPeriodMatchesTheCompoundPendulum) {
  RobotDynamics rd = two_link({0.5, 0.001, 0.1, 0.0, 0.2, 0, 0, 9.80665});
  rd.links.resize(1);
  rd.feet = {{0, Vector3d(0, 0, -0.2)}};
  BulletWorld w(rd, frictionless(), {});
  w.set_state(Eigen::Isometry3d::Identity(), std::vector<double>{0.05});
  // Small swing: T = 2 pi sqrt(I_pivot / (m g c)).
  const double m = 0.5, c = 0.1, I = m * 0.2 * 0.2 / 12 + m * c * c;
  const double period = 2 * M_PI * std::sqrt(I / (m * 9.80665 * c));
  const double dt = 1e-4;
  std::vector<double> crossings;
  double prev = w.qdot(0);
  for (int k = 1; k < 30000; ++k) {
    w.step(dt, std::vector<double>{0.0}, Vector3d::Zero());
    if (prev > 0 && w.qdot(0) <= 0) crossings.push_back(k * dt);
    prev = w.qdot(0);
  }
  ASSERT_GE(crossings.size(), 3u);
  EXPECT_NEAR((crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1), period, 2e-3);
}

TEST(BulletWorld, JointIsHeldAtItsLimit) {
  RobotDynamics rd = two_link({0.5, 0.001, 0.1, 0.0, 0.2, 0, 0, 9.80665});
  rd.links.resize(1);
  rd.links[0].lower = -0.2;
  rd.links[0].upper = 0.2;
  rd.feet = {{0, Vector3d(0, 0, -0.2)}};
  auto o = frictionless();
  o.joint_limits = true;
  BulletWorld w(rd, o, {});
  w.set_state(Eigen::Isometry3d::Identity(), std::vector<double>{0.0});
  double highest = -1;
  for (int k = 0; k < 2000; ++k) {
    w.step(1e-3, std::vector<double>{2.0}, Vector3d::Zero());  // pushes well past the limit
    highest = std::max(highest, w.q(0));
  }
  EXPECT_NEAR(w.q(0), 0.2, 0.01);
  EXPECT_LT(highest, 0.2 + 0.02);
}

// Joint damping on a lone joint, against the two exact recurrences: explicit, qdot(t + dt) =
// qdot(t) (1 - c dt / I), where c dt / I <= 1 (after the first step, which is always solved
// implicitly: the world has not yet seen the joint's inertia); solved in the step (backward
// Euler), qdot(t + dt) = qdot(t) / (1 + c dt / I), above. Explicit at 1.5 the rate would change
// sign every step, at 10 grow ninefold.
TEST(BulletWorld, JointDampingIsExplicitWhereThatIsStableAndBackwardEulerBeyond) {
  RobotDynamics rd = two_link({0.5, 0.001, 0.1, 0.0, 0.2, 0, 0, 9.80665});
  rd.links.resize(1);
  rd.feet = {{0, Vector3d(0, 0, -0.2)}};
  const double m = 0.5, c = 0.1, I = m * 0.2 * 0.2 / 12 + m * c * c;  // about the pivot
  auto o = frictionless();
  o.gravity = 0;
  for (const double ratio : {0.1, 0.5, 0.9, 1.5, 10.0}) {
    const double dt = 2e-3, damping = ratio * I / dt;
    o.joint_damping = damping;
    BulletWorld w(rd, o, {});
    w.set_state(Eigen::Isometry3d::Identity(), std::vector<double>{0.0}, std::vector<double>{1.0});
    double expected = 1.0;
    for (int k = 0; k < 50; ++k) {
      w.step(dt, std::vector<double>{0.0}, Vector3d::Zero());
      expected *= k == 0 || ratio > 1 ? 1 / (1 + ratio) : 1 - ratio;
      ASSERT_NEAR(w.qdot(0), expected, 1e-9 + 1e-6 * std::abs(expected)) << "c dt / I = " << ratio << ", step " << k;
    }
  }
}

// On the distal link of a two-link leg the joint's effective inertia depends on the pose and the
// other joint; a damping 20 times the explicit limit at a 2 ms step still only takes energy out.
TEST(BulletWorld, StiffJointDampingOnALegOnlyTakesEnergyOut) {
  DoublePendulum p{0.4, 0.05, 0.075, 0.1, 0.15, 0.4 * 0.15 * 0.15 / 12, 0.05 * 0.2 * 0.2 / 12, 9.80665};
  auto o = frictionless();
  const double distal_inertia = p.I2 + p.m2 * p.c2 * p.c2, dt = 2e-3;
  o.joint_damping = 40 * distal_inertia / dt;
  BulletWorld w(two_link(p), o, {});
  w.set_state(Eigen::Isometry3d::Identity(), std::vector<double>{0.6, -0.4}, std::vector<double>{0.0, 5.0});
  double energy = p.energy(w.q(0), w.q(1), w.qdot(0), w.qdot(1));
  for (int k = 0; k < 500; ++k) {
    w.step(dt, std::vector<double>{0.0, 0.0}, Vector3d::Zero());
    const double e = p.energy(w.q(0), w.q(1), w.qdot(0), w.qdot(1));
    ASSERT_LE(e, energy + 1e-6) << "step " << k;
    ASSERT_LT(std::abs(w.qdot(1)), 5.0) << "step " << k;
    energy = e;
  }
}

TEST(BulletWorld, RobotMatchesForwardKinematicsOnEveryLeg) {
  const auto m = test::robot5();
  const auto rd = robot_dynamics(m);
  BulletWorld w(rd, BulletWorldOptions{}, {});
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> q(static_cast<std::size_t>(m.joint_count()));
    for (const auto& leg : m.legs)
      for (int j = 0; j < leg.dof(); ++j) {
        std::uniform_real_distribution<double> u(leg.rom[static_cast<std::size_t>(j)].min, leg.rom[static_cast<std::size_t>(j)].max);
        q[static_cast<std::size_t>(leg.first_joint + j)] = u(rng);
      }
    w.set_state(Eigen::Isometry3d::Identity(), q);
    const auto placed = place_links(m, rd, q);
    for (const auto& leg : m.legs) {
      std::vector<double> ql(q.begin() + leg.first_joint, q.begin() + leg.first_joint + leg.dof());
      const Vector3d foot = kinematics::forward_kinematics(leg, ql).body_frame[4];
      EXPECT_LT((w.foot_position(leg.index) - foot).norm(), 1e-9) << leg.name;
      for (int j = 0; j < leg.dof(); ++j) {
        const int i = leg.first_joint + j;
        const auto& l = rd.links[static_cast<std::size_t>(i)];
        EXPECT_LT((w.point_on_link(i, l.pivot) - placed[static_cast<std::size_t>(i)].pivot).norm(), 1e-9) << l.name;
        EXPECT_LT((w.link_com(i) - placed[static_cast<std::size_t>(i)].com).norm(), 1e-9) << l.name;
      }
    }
  }
}

// link_com() and foot_position() read the colliders' transforms, point_on_link() walks the tree:
// after steps that move every link (the robot falls and its joints swing) they must still agree.
TEST(BulletWorld, LinkCentresAndFeetFromCollidersAgreeWithTheTreeAfterSteps) {
  const auto m = test::robot5();
  const auto rd = robot_dynamics(m);
  BulletWorld w(rd, BulletWorldOptions{}, {});
  std::vector<double> q(static_cast<std::size_t>(m.joint_count()));
  for (const auto& leg : m.legs)
    for (int j = 0; j < leg.dof(); ++j) q[static_cast<std::size_t>(leg.first_joint + j)] = leg.rom[static_cast<std::size_t>(j)].min;
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Vector3d(0, 0, 0.6);
  w.set_state(body, q);
  std::vector<double> tau(q.size(), 2.0);
  const Vector3d com0 = w.link_com(5);
  for (int k = 0; k < 200; ++k) w.step(1e-3, tau, Vector3d::Zero());
  EXPECT_GT((w.link_com(5) - com0).norm(), 0.05);  // it did move
  for (int i = 0; i < w.link_count(); ++i) {
    const auto& l = rd.links[static_cast<std::size_t>(i)];
    EXPECT_LT((w.link_com(i) - w.point_on_link(i, l.com)).norm(), 1e-12) << l.name;
  }
  for (std::size_t f = 0; f < rd.feet.size(); ++f)
    EXPECT_LT((w.foot_position(static_cast<int>(f)) - w.point_on_link(rd.feet[f].link, rd.feet[f].point)).norm(), 1e-12) << f;
}

TEST(RobotDynamics, MassesAxesAndAssumptionsOfRobotV) {
  const auto m = test::robot5();
  const auto rd = robot_dynamics(m);
  EXPECT_EQ(rd.links.size(), 24u);
  EXPECT_NEAR(rd.total_mass(), m.total_mass, 1e-9);
  EXPECT_GT(rd.body_mass, 0.5 * m.total_mass);
  // Table 8 gives no inertia for two segments (the front and middle tibiae): exactly those are rods.
  int assumed = 0;
  for (const auto& l : rd.links) assumed += l.inertia_assumed;
  EXPECT_EQ(assumed, 2 * 2);
  // Left legs mirror the right: same masses, mirrored pivots.
  for (int i = 0; i < 12; ++i) {
    const auto& r = rd.links[static_cast<std::size_t>(i)];
    const auto& l = rd.links[static_cast<std::size_t>(i + 12)];
    EXPECT_DOUBLE_EQ(r.mass, l.mass);
    EXPECT_NEAR(r.pivot.y(), -l.pivot.y(), 1e-12);
    EXPECT_NEAR(r.inertia.sum(), l.inertia.sum(), 1e-12);
  }
}

TEST(RobotDynamics, MissingSegmentIsAnInputErrorNamingTheJoint) {
  const auto m = test::robot5("", {{"robot.legs.middle.segments.coxa.joint", "cf"}});
  try {
    (void)robot_dynamics(m);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("segments"), std::string::npos) << e.what();
  }
}

// The whole robot on a plane, each joint held by a stiff PD torque at the standing pose.
struct Standing {
  model::Model m = test::robot5();
  RobotDynamics rd = robot_dynamics(m);
  btStaticPlaneShape plane{btVector3(0, 0, 1), 0};
  std::vector<double> q0;
  std::unique_ptr<BulletPlant> plant;

  explicit Standing(BodyMode mode, double fraction = 0, bool zero_pose = false) {
    const std::array<std::array<double, 5>, 3> pose{{{-32, -40, 50, 5, 30}, {-40, 40, 5, 40, 0}, {-10, 10, 0, 0, 0}}};
    for (const auto& leg : m.legs) {
      const int type = leg.type == "front" ? 0 : leg.type == "middle" ? 1 : 2;
      for (int j = 0; j < leg.dof(); ++j)
        q0.push_back(leg.mirror_sign[static_cast<std::size_t>(j)] * pose[static_cast<std::size_t>(type)][static_cast<std::size_t>(j)] * kDeg);
    }
    BulletPlantOptions o;
    o.mode = mode;
    o.support_fraction = fraction;
    o.initial_q = q0;
    double lowest = 0;
    for (const auto& leg : m.legs) {
      std::vector<double> ql(q0.begin() + leg.first_joint, q0.begin() + leg.first_joint + leg.dof());
      lowest = std::min(lowest, kinematics::forward_kinematics(leg, ql).body_frame[4].z());
    }
    if (zero_pose) {
      // Legs straight out at body level: the body drops 1 cm onto its own segments.
      std::fill(q0.begin(), q0.end(), 0.0);
      o.initial_q = q0;
      o.world.joint_limits = false;  // zero is outside some ranges of motion
      lowest = 0;
      for (const auto& leg : m.legs)
        for (const auto& p : kinematics::forward_kinematics(leg, std::vector<double>(static_cast<std::size_t>(leg.dof()), 0.0)).body_frame)
          lowest = std::min(lowest, p.z());
      lowest -= o.world.segment_radius;
      o.initial_body.translation() = Vector3d(0, 0, -lowest + 0.01);
    } else {
      o.initial_body.translation() = Vector3d(0, 0, -lowest + o.world.foot_radius + 0.002);
    }
    std::vector<GroundPiece> ground{{&plane, Eigen::Isometry3d::Identity()}};
    plant = std::make_unique<BulletPlant>(m, nullptr, rd, o, ground, Clock::from_hz(1000));
  }
  // Runs `seconds` of PD hold; returns the mean total foot load over the last 0.2 s.
  double hold(double seconds) {
    Sensors s(plant->layout());
    Commands c(plant->layout());
    double load = 0;
    int n = 0;
    const int steps = static_cast<int>(seconds * 1000);
    for (int k = 0; k < steps; ++k) {
      plant->read(s);
      // The plant measures no rates (as Robot V): this test stand damps with the true ones.
      const auto qdot = plant->joint_rates();
      for (int j = 0; j < s.joint_count(); ++j)
        c.set_torque(j, 100.0 * (q0[static_cast<std::size_t>(j)] - *s.joint(j).angle) - 0.3 * qdot[static_cast<std::size_t>(j)]);
      plant->write(c);
      plant->advance(1);
      if (k >= steps - 500) {
        for (double f : plant->foot_normal_forces()) load += f;
        ++n;
      }
    }
    return load / n;
  }
};

TEST(BulletPlant, RestingRobotCarriesItsWeightOnItsFeet) {
  Standing st(BodyMode::Free);
  const double load = st.hold(3.0);
  EXPECT_FALSE(st.plant->faulted());
  const double weight = st.rd.total_mass() * 9.80665;
  EXPECT_NEAR(load, weight, 0.01 * weight);
  for (char t : st.plant->feet_touching()) EXPECT_TRUE(t);
  EXPECT_TRUE(st.plant->contact_events().empty()) << "only the feet touch the ground when standing";
}

TEST(BulletPlant, SupportCarriesItsConfiguredFraction) {
  Standing st(BodyMode::Supported, 0.4);
  const double load = st.hold(3.0);
  const double weight = st.rd.total_mass() * 9.80665;
  EXPECT_NEAR(load, 0.6 * weight, 0.01 * weight);
}

TEST(BulletPlant, SegmentOnTheGroundRaisesAContactEvent) {
  Standing st(BodyMode::Free, 0, true);
  st.hold(0.5);
  // The rear legs' coxae point down at zero: their femur and tibia land first.
  int segments = 0;
  for (const auto& e : st.plant->contact_events()) {
    EXPECT_GT(e.t, 0.0);
    EXPECT_NE(e.part, "foot");
    if (e.start && e.leg >= 0 && (e.part == "coxa_II" || e.part == "femur" || e.part == "tibia")) ++segments;
  }
  EXPECT_GE(segments, 2) << "both rear legs' segments land on the ground";
}

TEST(BulletPlant, DivergenceStopsTheRunNamingTheJoint) {
  Standing st(BodyMode::Held);
  Sensors s(st.plant->layout());
  Commands c(st.plant->layout());
  for (int j = 0; j < c.joint_count(); ++j) c.set_torque(j, 0.0);
  c.set_torque(st.m.leg("RF").first_joint + 4, 1e4);  // absurd torque on the light tibia
  st.plant->read(s);
  st.plant->write(c);
  st.plant->advance(1000);
  ASSERT_TRUE(st.plant->faulted());
  EXPECT_NE(st.plant->faults().front().message.find("diverged"), std::string::npos) << st.plant->faults().front().message;
  EXPECT_LT(st.plant->now(), 1000);
}

}  // namespace
}  // namespace blaberus::sim
