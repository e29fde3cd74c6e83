// The seed's linear ground contact model at one foot: spring and damper along the normal, a
// tangential spring to the touchdown point while friction holds, Coulomb sliding beyond.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/errors.h"
#include "dsl/tree.h"
#include "sim/foot_ground_contact.h"

namespace blaberus::sim {
namespace {

using Eigen::Vector3d;
constexpr double kG = 9.80665;

Terrain flat() { return Terrain::from_config(dsl::TerrainConfig{}, {}, {}); }

dsl::GroundModelConfig ground() {
  dsl::GroundModelConfig g;
  g.model = dsl::GroundModelKind::SpringDamper;
  return g;
}

TEST(FootContact, NoForceAboveTheGround) {
  const Terrain t = flat();
  FootContactState s;
  s.touching = s.stuck = true;
  const auto f = foot_contact(ground(), t, Vector3d(0.1, 0.2, 1e-6), Vector3d(0.3, 0, -1), s);
  EXPECT_FALSE(f.touching);
  EXPECT_EQ(f.force, Vector3d::Zero());
  EXPECT_EQ(f.normal, 0.0);
  EXPECT_FALSE(s.touching);
  EXPECT_FALSE(s.stuck);
}

TEST(FootContact, APointMassSettlesWhereTheSpringCarriesIt) {
  const Terrain t = flat();
  const auto g = ground();
  const double m = 5.0, dt = 1e-4;
  Vector3d p(0.05, -0.02, 0.01), v = Vector3d::Zero();
  FootContactState s;
  FootContactForce f;
  for (int i = 0; i < 30000; ++i) {  // 3 s, semi-implicit Euler
    f = foot_contact(g, t, p, v, s);
    v += dt * (f.force / m - Vector3d(0, 0, kG));
    p += dt * v;
  }
  EXPECT_NEAR(p.z(), -m * kG / g.stiffness.si, 1e-6);
  EXPECT_NEAR(f.normal, m * kG, 1e-3);
  EXPECT_NEAR(f.force.head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(p.x(), 0.05, 1e-9);  // a vertical drop stays where it landed
  EXPECT_TRUE(s.stuck);
}

TEST(FootContact, TheGroundNeverPulls) {
  const Terrain t = flat();
  const auto g = ground();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> depth(-0.01, 0.0), vel(-3, 3);
  for (int i = 0; i < 2000; ++i) {
    FootContactState s;
    const Vector3d p(vel(rng) * 0.01, vel(rng) * 0.01, depth(rng));
    const Vector3d v(vel(rng), vel(rng), vel(rng));
    const auto f = foot_contact(g, t, p, v, s);
    EXPECT_GE(f.normal, 0.0);
    EXPECT_GE(f.force.z(), 0.0);
  }
  // Leaving fast: the damper would pull, the ground gives nothing instead.
  FootContactState s;
  const auto f = foot_contact(g, t, Vector3d(0, 0, -0.001), Vector3d(0, 0, 1.0), s);
  EXPECT_TRUE(f.touching);
  EXPECT_EQ(f.normal, 0.0);
  EXPECT_EQ(f.force.z(), 0.0);
}

TEST(FootContact, SticksUnderASmallSidewaysLoad) {
  const Terrain t = flat();
  const auto g = ground();
  FootContactState s;
  const double z = -0.002;  // 40 N on the default spring
  (void)foot_contact(g, t, Vector3d(0, 0, z), Vector3d::Zero(), s);
  const Vector3d anchor = s.anchor;
  EXPECT_NEAR((anchor - Vector3d(0, 0, 0)).norm(), 0.0, 1e-12);
  const double dx = 0.001;  // 20 N sideways, under 0.8 * 40 N
  const auto f = foot_contact(g, t, Vector3d(dx, 0, z), Vector3d::Zero(), s);
  EXPECT_TRUE(s.stuck);
  EXPECT_FALSE(f.slipping);
  EXPECT_EQ(s.anchor, anchor);
  EXPECT_NEAR(f.force.x(), -g.tangential_stiffness.si * dx, 1e-9);
  EXPECT_NEAR(f.force.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.normal, g.stiffness.si * 0.002, 1e-9);
  EXPECT_LE(f.force.head<2>().norm(), g.static_friction * f.normal);
}

TEST(FootContact, SlipsBeyondStaticFrictionAgainstTheVelocity) {
  const Terrain t = flat();
  const auto g = ground();
  FootContactState s;
  const double z = -0.002;
  (void)foot_contact(g, t, Vector3d(0, 0, z), Vector3d::Zero(), s);
  const Vector3d v(0.3, 0.4, 0);  // sliding at 0.5 m/s
  const Vector3d p(0.003, 0.001, z);  // 63 N of spring alone, over 0.8 * 40 N
  const auto f = foot_contact(g, t, p, v, s);
  const double n = g.stiffness.si * 0.002;
  EXPECT_TRUE(f.slipping);
  EXPECT_FALSE(s.stuck);
  EXPECT_NEAR(f.normal, n, 1e-9);
  const Vector3d ft(f.force.x(), f.force.y(), 0);
  EXPECT_NEAR(ft.norm(), g.kinetic_friction * n, 1e-9);
  EXPECT_NEAR((ft.normalized() + v.normalized()).norm(), 0.0, 1e-12);  // against the velocity
  // The anchor was dragged so that its spring alone would give the kinetic limit.
  const Vector3d stretch = Vector3d(p.x(), p.y(), 0) - s.anchor;
  EXPECT_NEAR(g.tangential_stiffness.si * stretch.norm(), g.kinetic_friction * n, 1e-9);
  EXPECT_NEAR(s.anchor.z(), 0.0, 1e-12);
}

TEST(FootContact, StickSlipWhileDraggedThenSticksWhenStopped) {
  const Terrain t = flat();
  auto g = ground();
  g.tangential_damping = {0};
  const double z = -0.002, n = g.stiffness.si * 0.002, speed = 0.01, dt = 1e-4;
  FootContactState s;
  (void)foot_contact(g, t, Vector3d(0, 0, z), Vector3d::Zero(), s);
  double peak = 0, first_slip_x = -1;
  std::vector<double> sliding;
  for (int i = 1; i <= 4000; ++i) {  // 40 mm at 10 mm/s
    const Vector3d p(speed * dt * i, 0, z);
    const auto f = foot_contact(g, t, p, Vector3d(speed, 0, 0), s);
    peak = std::max(peak, -f.force.x());
    if (f.slipping && first_slip_x < 0) first_slip_x = p.x();
    if (f.slipping) sliding.push_back(-f.force.x());
  }
  // Stuck up to the static limit, then sliding at the kinetic one.
  const double step = g.tangential_stiffness.si * speed * dt;  // force increment per step
  EXPECT_NEAR(peak, g.static_friction * n, step + 1e-9);
  EXPECT_NEAR(first_slip_x, g.static_friction * n / g.tangential_stiffness.si, speed * dt + 1e-12);
  ASSERT_GT(sliding.size(), 2000u);
  for (double fx : sliding) EXPECT_NEAR(fx, g.kinetic_friction * n, 1e-9);
  // Stopped: the foot sticks again where it is, held by the spring at the kinetic limit.
  const Vector3d stop(speed * dt * 4000, 0, z);
  const auto f = foot_contact(g, t, stop, Vector3d::Zero(), s);
  EXPECT_FALSE(f.slipping);
  EXPECT_TRUE(s.stuck);
  EXPECT_NEAR(-f.force.x(), g.kinetic_friction * n, 1e-9);
  // Pulled back a little, it stays stuck: the anchor holds.
  const Vector3d anchor = s.anchor;
  (void)foot_contact(g, t, stop - Vector3d(0.0005, 0, 0), Vector3d::Zero(), s);
  EXPECT_TRUE(s.stuck);
  EXPECT_EQ(s.anchor, anchor);
}

TEST(FootContact, OnASlopeTheForceIsAlongTheNormal) {
  dsl::TerrainConfig c;
  c.kind = dsl::TerrainKind::Wavy;
  c.amplitude = dsl::inches(1);
  c.wavelength = dsl::inches(24);
  const Terrain t = Terrain::from_config(c, {}, {});
  const auto g = ground();
  const double x = 0.02, y = 0.1;
  const Vector3d n = t.normal(x, y);
  ASSERT_LT(n.z(), 0.99);  // a real slope there
  const Vector3d p(x, y, t.height(x, y) - 0.003);
  FootContactState s;
  const auto f = foot_contact(g, t, p, Vector3d::Zero(), s);
  EXPECT_NEAR((f.force.normalized() - n).norm(), 0.0, 1e-12);
  EXPECT_NEAR(f.normal, g.stiffness.si * 0.003 * n.z(), 1e-9);  // depth below the tangent plane
  EXPECT_NEAR(f.force.norm(), f.normal, 1e-9);
  // The touchdown point is on the surface, straight along the normal from the foot.
  EXPECT_NEAR(((s.anchor - p).normalized() - n).norm(), 0.0, 1e-12);
}

TEST(FootContact, ImpossibleFrictionIsAnInputError) {
  auto g = ground();
  g.kinetic_friction = 0.9;
  try {
    validate_ground_model(g, SourceLoc{"s.yaml", 3, 1});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).key_path, "dynamics.ground.kinetic_friction");
    EXPECT_EQ(e.diagnostics().at(0).loc.line, 3);
  }
  g = ground();
  g.stiffness = {0};
  EXPECT_THROW(validate_ground_model(g, {}), InputError);
  EXPECT_NO_THROW(validate_ground_model(ground(), {}));
}

TEST(GroundModelConfig, TakesSpringsInAnyForcePerLengthUnit) {
  const dsl::Node n = dsl::parse_yaml("model: spring_damper\nstiffness: 100 lbf/in\ndamping: 2 lbf*s/in\nstatic_friction: 1.1\n", "s.yaml");
  dsl::ParseContext ctx;
  dsl::GroundModelConfig g;
  dsl::read_value(n, g, "dynamics.ground", ctx, {});
  ASSERT_TRUE(ctx.diags.empty()) << ctx.diags.front().str();
  EXPECT_EQ(g.model, dsl::GroundModelKind::SpringDamper);
  EXPECT_NEAR(g.stiffness.si, 100 * 4.4482216152605 / 0.0254, 1e-9);
  EXPECT_NEAR(g.damping.si, 2 * 4.4482216152605 / 0.0254, 1e-9);
  EXPECT_DOUBLE_EQ(g.static_friction, 1.1);
  EXPECT_DOUBLE_EQ(g.tangential_stiffness.si, 2e4);  // untouched default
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
