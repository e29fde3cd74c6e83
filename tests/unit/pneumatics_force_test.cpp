// Muscle force models: eq. 40 against its analytic values, the Sarosi form, slack, end stop,
// buckling, the free length, the inverse used by the tensioning reflex, and the volume derived
// from each law.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pneumatics/force_model.h"

namespace blaberus::pneumatics {
namespace {

using K = dsl::ForceModelKind;
constexpr double kPi = std::numbers::pi;

MuscleType festo20() {
  dsl::MuscleTypeConfig c;
  c.r0 = {0.01};
  c.alpha0 = dsl::degrees(22);
  c.max_contraction = 0.25;
  c.max_stretch = 0.03;
  c.sarosi = dsl::SarosiConfig{{1e-4}, {-8.7e-3}, {2.7e-3}, {415.0}, {-311.0}, -54.0, 0.0};
  return make_muscle_type("t", c);
}

TEST(TonduLopez, DefaultCoefficientsFollowTheBraidAngle) {
  const auto m = festo20();
  const double a0 = 22 * kPi / 180;
  EXPECT_NEAR(m.a, 3 / std::pow(std::tan(a0), 2), 1e-12);
  EXPECT_NEAR(m.b, 1 / std::pow(std::sin(a0), 2), 1e-12);
}

TEST(TonduLopez, ForceAtZeroContractionIsTheAnalyticValue) {
  const auto m = festo20();
  const double p = 5e5;  // gauge
  const double expected = kPi * 0.01 * 0.01 * p * (m.a - m.b);
  EXPECT_NEAR(muscle_force(m, K::TonduLopez, p, 0.0), expected, 1e-9 * expected);
  // (3 cos^2 - 1) / sin^2 form of a - b (Hannaford's eq. 37 at rest)
  const double a0 = 22 * kPi / 180;
  EXPECT_NEAR(m.a - m.b, (3 * std::pow(std::cos(a0), 2) - 1) / std::pow(std::sin(a0), 2), 1e-9);
}

TEST(TonduLopez, ForceAtMaximumContractionIsTheAnalyticValue) {
  auto m = festo20();
  m.a = 6.0;
  m.b = 3.0;  // free contraction 1 - sqrt(0.5) = 0.29 > 0.25: still pulling at the stroke's end
  const double p = 3e5, h = m.max_contraction;
  const double expected = kPi * 0.01 * 0.01 * p * (6.0 * (1 - h) * (1 - h) - 3.0);
  ASSERT_GT(expected, 0);
  EXPECT_NEAR(muscle_force(m, K::TonduLopez, p, h), expected, 1e-9 * expected);
  // Pushed beyond its stroke the muscle is slack.
  EXPECT_EQ(muscle_force(m, K::TonduLopez, p, h + 0.01), 0.0);
}

TEST(TonduLopez, ForceScalesWithPressure) {
  const auto m = festo20();
  EXPECT_NEAR(muscle_force(m, K::TonduLopez, 4e5, 0.05), 2 * muscle_force(m, K::TonduLopez, 2e5, 0.05), 1e-9);
}

TEST(Sarosi, MatchesItsFormula) {
  const auto m = festo20();
  const double p = 4e5, h = 0.1;
  const double expected = (1e-4 * p + 415) * std::exp(-54 * h) - 8.7e-3 * p * h + 2.7e-3 * p - 311;
  EXPECT_NEAR(model_force(m, K::Sarosi, p, h), expected, 1e-9);
}

TEST(Sarosi, HeldBelowItsSmallestFittedContraction) {
  auto m = festo20();
  m.sarosi.h_min = 0.0133;
  EXPECT_DOUBLE_EQ(model_force(m, K::Sarosi, 4e5, -0.02), model_force(m, K::Sarosi, 4e5, 0.0133));
}

TEST(Slack, NoForceWithoutPressureAndNoPush) {
  auto m = festo20();
  m.a = 18.7;  // eq. 40 as fitted to the DMSP-20: its free contraction lies inside the stroke
  m.b = 11.0;
  // The braid-angle defaults still pull at the end of the stroke; pushed beyond it, slack.
  EXPECT_GT(model_force(festo20(), K::TonduLopez, 3e5, 0.27), 0.0);
  EXPECT_EQ(muscle_force(festo20(), K::TonduLopez, 3e5, 0.27), 0.0);
  for (const auto k : {K::TonduLopez, K::Sarosi}) {
    EXPECT_EQ(muscle_force(m, k, 0.0, 0.1), 0.0);
    EXPECT_EQ(muscle_force(m, k, -1e4, 0.1), 0.0);  // below ambient: still no push
    // Beyond the free length the models go negative; the muscle goes slack.
    const double hf = free_contraction(m, k, 3e5);
    EXPECT_LT(model_force(m, k, 3e5, hf + 0.02), 0.0);
    EXPECT_EQ(muscle_force(m, k, 3e5, hf + 0.02), 0.0);
    for (double h = -0.03; h <= 0.3; h += 0.005) EXPECT_GE(muscle_force(m, k, 3e5, h), 0.0) << h;
  }
}

TEST(FreeContraction, IsWhereTheModelForceVanishes) {
  const auto m = festo20();
  for (const double p : {1.5e5, 3e5, 4.5e5}) {
    const double h = free_contraction(m, K::Sarosi, p);
    ASSERT_GT(h, -m.max_stretch);
    ASSERT_LT(h, m.max_contraction);
    EXPECT_NEAR(model_force(m, K::Sarosi, p, h), 0.0, 1e-6);
  }
  // More pressure contracts further (Festo: the free length shortens with pressure).
  EXPECT_LT(free_contraction(m, K::Sarosi, 1.5e5), free_contraction(m, K::Sarosi, 4.5e5));
  // eq. 40's free contraction is 1 - sqrt(b / a) at any pressure, within the stroke
  auto t = m;
  t.a = 18.7;
  t.b = 11.0;
  EXPECT_NEAR(free_contraction(t, K::TonduLopez, 3e5), 1 - std::sqrt(11.0 / 18.7), 1e-12);
  EXPECT_EQ(free_contraction(m, K::TonduLopez, 3e5), m.max_contraction);  // 0.377 for the braid-angle defaults
}

TEST(EndStop, StretchBeyondTheLimitIsStiff) {
  const auto m = festo20();
  const double at = muscle_force(m, K::TonduLopez, 0.0, -0.03);
  EXPECT_NEAR(muscle_force(m, K::TonduLopez, 0.0, -0.031) - at, m.stretch_stiffness * 0.001, 1e-6);
}

TEST(Buckling, StiffThenSuddenCollapse) {
  auto m = festo20();
  m.buckling = true;
  m.buckling_stiffness = 2e4;
  m.collapse_force = 40;
  m.residual = 0.1;
  // Unpressurised: the free length is the rest length; compression pushes back linearly ...
  EXPECT_NEAR(muscle_force(m, K::TonduLopez, 0.0, 0.001), -20.0, 1e-9);
  EXPECT_NEAR(muscle_force(m, K::TonduLopez, 0.0, 0.002), -40.0, 1e-9);
  // ... until it buckles and offers little resistance.
  EXPECT_NEAR(muscle_force(m, K::TonduLopez, 0.0, 0.003), -4.0, 1e-9);
  EXPECT_NEAR(muscle_force(m, K::TonduLopez, 0.0, 0.1), -4.0, 1e-9);
  // Without the option the same muscle is merely slack.
  m.buckling = false;
  EXPECT_EQ(muscle_force(m, K::TonduLopez, 0.0, 0.001), 0.0);
}

TEST(PressureForTension, InvertsBothModels) {
  const auto m = festo20();
  for (const auto k : {K::TonduLopez, K::Sarosi}) {
    const double p = pressure_for_tension(m, k, 50.0, 0.05);
    ASSERT_TRUE(std::isfinite(p));
    EXPECT_NEAR(model_force(m, k, p, 0.05), 50.0, 1e-6);
  }
  // Where eq. 40 cannot pull at any pressure there is no such pressure.
  EXPECT_TRUE(std::isinf(pressure_for_tension(m, K::TonduLopez, 10.0, 0.5)));
}

TEST(Volume, IsEq39sCylinderWhereAAndBFollowTheBraidAngle) {
  // festo20() leaves a, b to their alpha0 defaults: then eq. 40 is eq. 39's virtual work and the
  // volume derived from it must be eq. 39's cylinder, r^2 = r0^2 (1 - cos^2 a0 (1 - h)^2) / sin^2 a0.
  const auto m = festo20();
  const double l0 = 0.2, a0 = 22 * kPi / 180, c2 = std::pow(std::cos(a0), 2), s2 = std::pow(std::sin(a0), 2);
  for (double h = -m.max_stretch; h <= m.max_contraction + 1e-12; h += 0.01) {
    const double g = 1 - h;
    const double cylinder = kPi * 0.01 * 0.01 * (1 - c2 * g * g) / s2 * l0 * g;
    EXPECT_NEAR(muscle_volume(m, K::TonduLopez, l0, h), cylinder, 1e-12 * cylinder) << h;
  }
  EXPECT_EQ(elastic_energy(m, K::TonduLopez, l0, 0.1), 0.0);
}

TEST(Volume, VirtualWorkGivesEachLawsPressureTerm) {
  // -p dV/dl = p A(h) and dU/dl = E(h) for both laws, from the tube's volume at rest; the volume
  // grows with contraction and stays positive over the stroke.
  auto m = festo20();
  m.a = 18.7;  // a fit (the shipped one is close): no longer the braid angle's a, b
  m.b = 11.0;
  m.sarosi.h_min = 0.0133;
  const double l0 = 0.15, dh = 1e-6;
  for (const auto k : {K::TonduLopez, K::Sarosi}) {
    EXPECT_NEAR(muscle_volume(m, k, l0, 0.0), kPi * 0.01 * 0.01 * l0, 1e-15);
    double last = 0;
    for (double h = -m.max_stretch + 2 * dh; h < m.max_contraction - 2 * dh; h += 0.0037) {
      const auto t = force_terms(m, k, h);
      const double dv_dh = (muscle_volume(m, k, l0, h + dh) - muscle_volume(m, k, l0, h - dh)) / (2 * dh);
      EXPECT_NEAR(dv_dh / l0, std::max(0.0, t.area), 1e-6 * std::abs(t.area) + 1e-12) << h;
      const double du_dl = (elastic_energy(m, k, l0, h + dh) - elastic_energy(m, k, l0, h - dh)) / (-2 * dh * l0);
      EXPECT_NEAR(du_dl, t.offset, 1e-6 * std::abs(t.offset) + 1e-9) << h;
      const double v = muscle_volume(m, k, l0, h);
      EXPECT_GT(v, 0.0);
      EXPECT_GE(v, last);
      last = v;
    }
  }
  // Eq. 40 with these a, b pulls at no pressure beyond 1 - sqrt(b/a) (23 %): the slack muscle's
  // volume stays put there, and beyond max_contraction for either law.
  const double h_free = 1 - std::sqrt(m.b / m.a);
  EXPECT_DOUBLE_EQ(muscle_volume(m, K::TonduLopez, l0, h_free + 0.005), muscle_volume(m, K::TonduLopez, l0, m.max_contraction));
  EXPECT_GT(muscle_volume(m, K::TonduLopez, l0, h_free - 0.005), muscle_volume(m, K::TonduLopez, l0, h_free - 0.01));
  for (const auto k : {K::TonduLopez, K::Sarosi})
    EXPECT_DOUBLE_EQ(muscle_volume(m, k, l0, m.max_contraction + 0.05), muscle_volume(m, k, l0, m.max_contraction));
  // Past the end stop the law is held at the stop, and so is the volume's slope.
  for (const auto k : {K::TonduLopez, K::Sarosi}) {
    const double s = m.max_stretch, slope = force_terms(m, k, -s).area * l0;
    EXPECT_NEAR(muscle_volume(m, k, l0, -s - 0.01), muscle_volume(m, k, l0, -s) - 0.01 * slope, 1e-12);
  }
}

}  // namespace
}  // namespace blaberus::pneumatics
