// The seed's ground (linear spring, viscous damper and Coulomb friction at point feet) as Bullet's
// compliant contact, against independent answers: a stool dropped at damping ratios 0.7 and 1.0
// follows an independently integrated spring-damper and settles at its static sink; a light foot
// pressed with a tripod's share of the weight (49 N) sinks F / k, where the same force applied
// explicitly diverges; a push below the friction limit sticks, above it slides against mu N, in
// every direction; the keys' units and bad values.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "dsl/tree.h"
#include "sim/bullet_world.h"
#include "sim/foot_ground_contact.h"

namespace blaberus::sim {
namespace {

using Eigen::Vector3d;
constexpr double kG = 9.80665;
constexpr double kDt = 1e-3;      // the default physics step
constexpr double kK = 2e4;        // the default stiffness [N/m]
constexpr double kRadius = 0.005; // foot sphere [m]

// A rod link from `pivot` to `end`, turning about y.
LinkDynamics rod(int parent, const Vector3d& pivot, const Vector3d& end, double mass) {
  LinkDynamics l;
  l.name = "rod";
  l.part = "tibia";
  l.parent = parent;
  l.pivot = pivot;
  l.axis = Vector3d::UnitY();
  l.end = end;
  l.mass = mass;
  l.com = 0.5 * (pivot + end);
  const double I = mass * (end - pivot).squaredNorm() / 12.0 + 1e-7;
  l.inertia = Vector3d(I, I, I);
  l.lower = l.upper = 0;  // the stool's legs are locked by their limits
  return l;
}

BulletWorldOptions seed_ground(double damping, double mu = 0.8) {
  BulletWorldOptions o;
  o.linear_damping = 0;
  o.angular_damping = 0;
  o.foot_radius = kRadius;
  o.segment_radius = 0.002;
  o.foot_stiffness = kK;
  o.foot_damping = damping;
  o.foot_friction = mu;
  o.friction_cone = true;
  return o;
}

// A three-legged stool of 15 kg, 49 N per foot (a tripod's share of Robot V), its centre of mass
// low so that a push above the friction limit slides it rather than tips it.
struct Stool {
  static constexpr double kLeg = 0.03, kSpread = 0.15;
  RobotDynamics rd;
  btStaticPlaneShape plane{btVector3(0, 0, 1), 0};
  std::unique_ptr<BulletWorld> w;
  explicit Stool(const BulletWorldOptions& o, double drop = 0) {
    rd.body_mass = 3 * 49.0 / kG - 0.3;
    rd.body_inertia = Vector3d(0.1, 0.1, 0.2);
    rd.body_half_extents = Vector3d(0.02, 0.02, 0.005);
    for (int i = 0; i < 3; ++i) {
      const double a = 2 * M_PI * i / 3;
      const Vector3d pivot(kSpread * std::cos(a), kSpread * std::sin(a), 0);
      rd.links.push_back(rod(-1, pivot, pivot - Vector3d(0, 0, kLeg), 0.1));
      rd.feet.push_back({i, pivot - Vector3d(0, 0, kLeg)});
    }
    w = std::make_unique<BulletWorld>(rd, o, std::vector<GroundPiece>{{&plane, Eigen::Isometry3d::Identity()}});
    Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
    body.translation().z() = kLeg + kRadius + drop;
    w->set_state(body, std::vector<double>(3, 0.0));
  }
  double mass() const { return rd.total_mass(); }
  // Body height above the height at which the feet just touch: minus the sink.
  double lift() const { return w->body_pose().translation().z() - kLeg - kRadius; }
  void step(const Vector3d& push = Vector3d::Zero()) { w->step(kDt, std::vector<double>(3, 0.0), push); }
};

// Sink x of a mass m on a spring k and damper c that never pulls, dropped from `drop`: RK4 at a
// hundredth of the physics step. Returns the largest sink.
double reference_peak_sink(double m, double k, double c, double drop) {
  double x = -drop, v = 0;
  double peak = 0;
  auto acc = [&](double xx, double vv) { return kG - (xx > 0 ? std::max(0.0, k * xx + c * vv) : 0.0) / m; };
  const double h = kDt / 100;
  for (int i = 0; i < 100000; ++i) {
    const double a1 = acc(x, v), a2 = acc(x + h / 2 * v, v + h / 2 * a1), a3 = acc(x + h / 2 * (v + h / 2 * a1), v + h / 2 * a2),
                 a4 = acc(x + h * (v + h / 2 * a2), v + h * a3);
    x += h * (v + h / 6 * (a1 + a2 + a3));
    v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    peak = std::max(peak, x);
  }
  return peak;
}

TEST(SeedGround, StoolDroppedAtNearCriticalDampingSettlesLikeTheSpringDamper) {
  for (const double zeta : {0.7, 1.0}) {
    const double drop = 0.01;
    const double m = 3 * 49.0 / kG, k = 3 * kK;  // the stool's mass; three feet in parallel
    const double c = zeta * 2 * std::sqrt(k * m);
    Stool st(seed_ground(c / 3), drop);
    double peak = 0;
    for (int i = 0; i < 1500; ++i) {
      st.step();
      ASSERT_TRUE(std::isfinite(st.lift())) << "zeta " << zeta << " at step " << i;
      peak = std::max(peak, -st.lift());
    }
    const double sink = m * kG / k;
    const double ref = reference_peak_sink(m, k, c, drop);
    SCOPED_TRACE(testing::Message() << "zeta " << zeta << ": peak sink " << peak * 1e3 << " mm, reference " << ref * 1e3 << " mm");
    EXPECT_NEAR(peak, ref, 0.06 * ref) << "the overshoot of the implicitly integrated spring-damper";
    EXPECT_NEAR(-st.lift(), sink, 0.02 * sink) << "at rest after 1.5 s";
    EXPECT_LT(std::abs(st.w->body_velocity().z()), 1e-4);
    double load = 0;
    for (double f : st.w->contacts().foot_normal_force) load += f;
    EXPECT_NEAR(load, m * kG, 0.01 * m * kG);
  }
}

// One light rod (0.1 kg, 0.2 m) from a held body, its foot just touching the ground, pressed down
// by a joint torque with 49 N: the foot's own effective mass is m/3 = 0.033 kg. The rod is level with
// the foot sphere's centre, so the foot moves (nearly) straight down, and the
// rod's capsule clears the ground (a capsule at ground level would carry part of the load).
struct LightFoot {
  static constexpr double kLength = 0.2, kMass = 0.1, kForce = 49.0, kPivot = -0.05;  // below the body's box
  RobotDynamics rd;
  btStaticPlaneShape plane{btVector3(0, 0, 1), 0};
  std::unique_ptr<BulletWorld> w;
  explicit LightFoot(BulletWorldOptions o) {
    o.fixed_base = true;
    o.joint_limits = false;
    rd.body_mass = 1;
    rd.body_inertia = Vector3d(0.01, 0.01, 0.01);
    rd.body_half_extents = Vector3d(0.01, 0.01, 0.01);
    rd.links.push_back(rod(-1, Vector3d(0, 0, kPivot + kRadius), Vector3d(kLength, 0, kPivot + kRadius), kMass));
    rd.feet.push_back({0, Vector3d(kLength, 0, kPivot + kRadius)});
    Eigen::Isometry3d ground = Eigen::Isometry3d::Identity();
    ground.translation().z() = kPivot;
    w = std::make_unique<BulletWorld>(rd, o, std::vector<GroundPiece>{{&plane, ground}});
    w->set_state(Eigen::Isometry3d::Identity(), std::vector<double>{0.0});
  }
  // The force the foot presses with: the torque's and the rod's own weight.
  static double force() { return kForce + kMass * kG / 2; }
  double sink() const { return kPivot + kRadius - w->foot_position(0).z(); }
  double torque() const { return kForce * kLength; }
};

TEST(SeedGround, LightFootUnderATripodShareSinksWeightOverStiffness) {
  const double c = 450;  // the default: ratio 0.71 for a tripod's 5 kg share, 8.7 for this foot
  LightFoot lf(seed_ground(c, 0.0));  // frictionless: the normal law alone (with mu 0.8 the sticking foot takes 3 % off it)
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    lf.w->step(kDt, std::vector<double>{lf.torque()}, Vector3d::Zero());
    worst = std::max(worst, std::abs(lf.sink()));
  }
  const double sink = LightFoot::force() / kK;
  EXPECT_NEAR(lf.sink(), sink, 0.02 * sink);
  EXPECT_LT(worst, 1.05 * sink) << "an overdamped foot does not overshoot";
  EXPECT_NEAR(lf.w->contacts().foot_normal_force[0], LightFoot::force(), 0.01 * LightFoot::force());
  EXPECT_TRUE(lf.w->contacts().foot_touching[0]);
}

// The same foot with the same spring and damper applied as an explicit force once per step, from
// a backward-difference velocity (the engine's former spring_damper): b dt / m = 13.5, far past
// the explicit limit of 2. It diverges, which is what the test above would catch.
TEST(SeedGround, TheSameDampingAppliedExplicitlyDiverges) {
  BulletWorldOptions o = seed_ground(0);
  o.foot_stiffness = 0;
  o.feet_collide = false;
  LightFoot lf(o);
  Vector3d prev = lf.w->foot_position(0);
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    const Vector3d p = lf.w->foot_position(0);
    const double v = (p.z() - prev.z()) / kDt, depth = kRadius - p.z();
    prev = p;
    const Vector3d f(0, 0, depth > 0 ? std::max(0.0, kK * depth - 450 * v) : 0.0);
    lf.w->step(kDt, std::vector<double>{lf.torque()}, Vector3d::Zero(), std::vector<Vector3d>{f});
    worst = std::max(worst, std::abs(lf.w->qdot(0)));
  }
  EXPECT_GT(worst, 50.0) << "rad/s: the explicit damper pumps the light foot up to Bullet's velocity cap";
}

// A horizontal push at the stool's centre of mass, `ratio` times its weight, after it settled.
// Returns the body's travel [m] and its mean acceleration over the last 0.3 s of 0.5 s [m/s^2].
std::pair<double, double> push(Stool& st, double ratio, const Vector3d& dir) {
  for (int i = 0; i < 300; ++i) st.step();
  const Vector3d x0 = st.w->body_pose().translation();
  const Vector3d f = ratio * st.mass() * kG * dir.normalized();
  double v1 = 0;
  for (int i = 0; i < 500; ++i) {
    st.step(f);
    if (i == 199) v1 = st.w->body_velocity().dot(dir.normalized());
  }
  const double v2 = st.w->body_velocity().dot(dir.normalized());
  return {(st.w->body_pose().translation() - x0).dot(dir.normalized()), (v2 - v1) / 0.3};
}

TEST(SeedGround, CoulombFrictionSticksBelowTheLimitAndSlidesAgainstMuN) {
  const double mu = 0.8;
  // Along x, along y and between: one friction direction per contact would leave one free.
  for (const Vector3d& dir : {Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(-1, 1, 0)}) {
    SCOPED_TRACE(testing::Message() << "push along " << dir.transpose());
    {
      Stool st(seed_ground(450, mu));
      const double ratio = 0.9 * mu;
      const auto [travel, a] = push(st, ratio, dir);
      // Bullet's iterative solver lets a held foot creep a few mm in the first steps (measured
      // 0.2 to 7 mm at 10 iterations), then the friction balances the push.
      EXPECT_LT(std::abs(travel), 0.01) << "a sticking foot holds";
      EXPECT_NEAR(ratio - a / kG, ratio, 0.01 * ratio) << "friction carries the whole push";
    }
    {
      Stool st(seed_ground(450, mu));
      const double ratio = 1.1 * mu;
      const auto [travel, a] = push(st, ratio, dir);
      EXPECT_GT(travel, 0.05) << "it slides";
      EXPECT_NEAR(ratio - a / kG, mu, 0.03 * mu) << "a sliding foot's friction over its load";
    }
  }
}

dsl::GroundModelConfig spring_damper() {
  dsl::GroundModelConfig g;
  g.model = dsl::GroundModelKind::SpringDamper;
  return g;
}

TEST(SeedGround, FrictionDefaultsToTheFootsOwnCoefficient) {
  auto g = spring_damper();
  EXPECT_DOUBLE_EQ(sim::seed_ground(g, 0.35).friction, 0.35);
  g.friction = 0.9;
  const SeedGround s = sim::seed_ground(g, 0.35);
  EXPECT_DOUBLE_EQ(s.friction, 0.9);
  EXPECT_DOUBLE_EQ(s.stiffness, 2e4);
  EXPECT_DOUBLE_EQ(s.damping, 450);
}

TEST(SeedGround, ImpossibleValuesAreAnInputErrorNamingTheKey) {
  auto g = spring_damper();
  g.friction = -0.1;
  try {
    validate_ground_model(g, 0.5, SourceLoc{"s.yaml", 3, 1});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).key_path, "dynamics.ground.friction");
    EXPECT_EQ(e.diagnostics().at(0).loc.line, 3);
  }
  g = spring_damper();
  g.stiffness = {0};
  EXPECT_THROW(validate_ground_model(g, 0.5, {}), InputError);
  g = spring_damper();
  g.damping = {-1};
  try {
    validate_ground_model(g, 0.5, {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).key_path, "dynamics.ground.damping");
  }
  EXPECT_NO_THROW(validate_ground_model(spring_damper(), 0.5, {}));
}

TEST(GroundModelConfig, TakesSpringsInAnyForcePerLengthUnit) {
  const dsl::Node n = dsl::parse_yaml("model: spring_damper\nstiffness: 100 lbf/in\ndamping: 2 lbf*s/in\nfriction: 1.1\n", "s.yaml");
  dsl::ParseContext ctx;
  dsl::GroundModelConfig g;
  dsl::read_value(n, g, "dynamics.ground", ctx, {});
  ASSERT_TRUE(ctx.diags.empty()) << ctx.diags.front().str();
  EXPECT_EQ(g.model, dsl::GroundModelKind::SpringDamper);
  EXPECT_NEAR(g.stiffness.si, 100 * 4.4482216152605 / 0.0254, 1e-9);
  EXPECT_NEAR(g.damping.si, 2 * 4.4482216152605 / 0.0254, 1e-9);
  EXPECT_EQ(g.friction, 1.1);
  const dsl::Node bad = dsl::parse_yaml("stiffness: 5 N\n", "s.yaml");
  dsl::ParseContext bctx;
  dsl::read_value(bad, g, "dynamics.ground", bctx, {});
  ASSERT_EQ(bctx.diags.size(), 1u);
  EXPECT_EQ(bctx.diags[0].key_path, "dynamics.ground.stiffness");
  EXPECT_EQ(bctx.diags[0].message, "'5 N' is a force; expected a force per length");
  EXPECT_EQ(bctx.diags[0].hint, "units for force per length: N/m, kN/m, lbf/in, kg/s^2");
}

}  // namespace
}  // namespace blaberus::sim
