// Valve mass flow: the seed's eqs. 41-43 and ISO 6358, choked/subsonic continuity, direction.
#include <gtest/gtest.h>

#include <cmath>

#include "pneumatics/flow.h"

namespace blaberus::pneumatics {
namespace {

constexpr double kApCq = 1.8e-5 * 0.3048 * 0.3048;  // Nelson's 1.8e-5 ft^2
constexpr double kAtm = 101325, kT = 293.15;
const double kSupply = kAtm + 90 * 6894.757293168361;  // 90 psi gauge

TEST(SeedFlow, ChokedFlowMatchesEquation43) {
  const double g = 1.4, R = 287.05;
  const double cm = std::sqrt(g / R * std::pow(2 / (g + 1), (g + 1) / (g - 1)));
  const double expected = kApCq * kSupply * cm / std::sqrt(kT);
  EXPECT_NEAR(seed_mass_flow(kApCq, kSupply, kAtm, kT), expected, 1e-12);
  EXPECT_NEAR(expected, 2.84e-3, 0.02e-3);  // about 2.8 g/s into an empty muscle at 90 psi
  // Choked: the downstream pressure does not matter below the critical ratio.
  EXPECT_DOUBLE_EQ(seed_mass_flow(kApCq, kSupply, 0.3 * kSupply, kT), seed_mass_flow(kApCq, kSupply, 0.5 * kSupply, kT));
}

TEST(SeedFlow, ContinuousAtTheCriticalRatio) {
  const double rc = seed_critical_ratio();
  EXPECT_NEAR(rc, 0.528, 5e-4);
  const double below = seed_mass_flow(kApCq, kSupply, (rc - 1e-9) * kSupply, kT);
  const double above = seed_mass_flow(kApCq, kSupply, (rc + 1e-9) * kSupply, kT);
  EXPECT_NEAR(above / below, 1.0, 1e-7);
  // and monotone falling to zero as the ratio goes to 1
  double last = below;
  for (double r = rc + 0.01; r < 1.0; r += 0.01) {
    const double q = seed_mass_flow(kApCq, kSupply, r * kSupply, kT);
    EXPECT_LT(q, last) << r;
    last = q;
  }
  EXPECT_EQ(seed_mass_flow(kApCq, kSupply, kSupply, kT), 0.0);
}

TEST(IsoFlow, ContinuousAtTheCriticalRatioAndChokedBelow) {
  const double C = 3.3e-9, b = 0.3;
  const double choked = C * kIsoRho0 * kSupply;
  EXPECT_NEAR(iso6358_mass_flow(C, b, kSupply, 0.1 * kSupply, kIsoT0), choked, 1e-15);
  EXPECT_NEAR(iso6358_mass_flow(C, b, kSupply, (b + 1e-9) * kSupply, kIsoT0) / choked, 1.0, 1e-7);
  // ellipse: at r = (1 + b) / 2 the factor is sqrt(1 - 0.25)
  EXPECT_NEAR(iso6358_mass_flow(C, b, kSupply, 0.65 * kSupply, kIsoT0) / choked, std::sqrt(0.75), 1e-9);
  EXPECT_EQ(iso6358_mass_flow(C, b, kSupply, kSupply, kIsoT0), 0.0);
}

TEST(Flow, DirectionForInletAndOutlet) {
  for (const auto kind : {dsl::FlowModelKind::Seed, dsl::FlowModelKind::Iso6358}) {
    const FlowLaw law{kind, kApCq, 3.3e-9, 0.3};
    const double chamber = kAtm + 2e5;
    // inlet: supply -> chamber, positive while the supply is higher, reversed when not
    EXPECT_GT(mass_flow(law, kSupply, kT, chamber, kT), 0.0);
    EXPECT_LT(mass_flow(law, kSupply, kT, kSupply + 1e5, kT), 0.0);
    // outlet: chamber -> atmosphere, positive (air leaves); an evacuated chamber draws air in
    EXPECT_GT(mass_flow(law, chamber, kT, kAtm, kT), 0.0);
    EXPECT_LT(mass_flow(law, 0.8 * kAtm, kT, kAtm, kT), 0.0);
    // antisymmetric
    EXPECT_DOUBLE_EQ(mass_flow(law, chamber, kT, kAtm, kT), -mass_flow(law, kAtm, kT, chamber, kT));
  }
}

TEST(Flow, IsoConductanceEquivalentToTheSeedValveWhenChoked) {
  // The robot file's ISO C was chosen to match A_p C_q when choked at 20 C: check that choice.
  const double seed = seed_mass_flow(kApCq, kSupply, kAtm, kIsoT0);
  const double iso = iso6358_mass_flow(3.3e-9, 0.3, kSupply, kAtm, kIsoT0);
  EXPECT_NEAR(iso / seed, 1.0, 0.02);
}

}  // namespace
}  // namespace blaberus::pneumatics
