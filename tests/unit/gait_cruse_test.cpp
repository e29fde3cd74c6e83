// The Cruse network: tripod convergence under the equal-stance-duration policy, the pattern it
// produces with the seed's unequal strokes at one ground speed, the 60 ms mechanism windows at
// the control rate, speed changes and the PEP clamps.
#include <gtest/gtest.h>

#include <cstdio>

#include "gait_support.h"

namespace blaberus {
namespace {

struct CruseFixture : ::testing::Test {
  static void SetUpTestSuite() {
    model_ = new model::Model(test::robot5());
    ranges_ = new std::vector<gait::PepRange>(test::workspace_pep_ranges(*model_));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete ranges_;
  }
  gait::CruseOptions options(dsl::StrokePolicy policy) const {
    dsl::GaitConfig cfg;
    cfg.policy = policy;
    auto o = gait::cruse_options(cfg, 1e-3);
    o.pep_ranges = *ranges_;
    return o;
  }
  static model::Model* model_;
  static std::vector<gait::PepRange>* ranges_;
};
model::Model* CruseFixture::model_ = nullptr;
std::vector<gait::PepRange>* CruseFixture::ranges_ = nullptr;

TEST_F(CruseFixture, EqualStanceDurationSettlesIntoATripodFromRandomStarts) {
  std::mt19937_64 rng(4);
  int settled = 0;
  for (int run = 0; run < 40; ++run) {
    auto o = options(dsl::StrokePolicy::EqualStanceDuration);
    o.initial_phases = test::random_phases(rng);
    gait::CruseGait g(test::default_paths(*model_), o);
    test::run_ideal(g, 24.0);
    const auto m = analysis::gait_metrics(g.events(), 6, 0.1, 24.0);
    if (m.settled && m.settle_cycle <= 8) ++settled;
    else std::printf("run %d: settled %d at cycle %d of %d\n", run, m.settled, m.settle_cycle, m.rf_cycles);
  }
  EXPECT_GE(settled, 38);  // 95 % of 40
}

// One leg's mechanism outputs tick by tick after its touch-down.
struct Trace {
  std::vector<bool> m1, m2;
  std::vector<double> x;
};
Trace after_touchdown(gait::CruseGait& g, int leg, int ticks) {
  std::vector<double> measured(6);
  for (int i = 0; i < 6; ++i) measured[static_cast<std::size_t>(i)] = g.legs()[static_cast<std::size_t>(i)].target.x();
  Trace tr;
  bool was_stance = g.legs()[static_cast<std::size_t>(leg)].stance, recording = false;
  for (long k = 1; k < 20000 && static_cast<int>(tr.m1.size()) < ticks; ++k) {
    g.step(k * 1e-3, 1e-3, measured);
    for (int i = 0; i < 6; ++i) measured[static_cast<std::size_t>(i)] = g.legs()[static_cast<std::size_t>(i)].target.x();
    const bool st = g.legs()[static_cast<std::size_t>(leg)].stance;
    if (st && !was_stance) recording = true;
    was_stance = st;
    if (recording) {
      tr.m1.push_back(g.signals(leg).m1);
      tr.m2.push_back(g.signals(leg).m2);
      tr.x.push_back(g.legs()[static_cast<std::size_t>(leg)].target.x());
    }
  }
  return tr;
}

TEST_F(CruseFixture, TextTimingGivesSixtyMillisecondWindowsAtTheControlRate) {
  auto o = options(dsl::StrokePolicy::EqualStanceDuration);
  o.initial_phases = {0.8, 0.3, 0.8, 0.3, 0.8, 0.3};
  gait::CruseGait g(test::default_paths(*model_), o);
  const Trace tr = after_touchdown(g, 0, 200);
  ASSERT_EQ(tr.m1.size(), 200u);
  for (int k = 0; k < 200; ++k) {
    EXPECT_EQ(tr.m1[static_cast<std::size_t>(k)], k < 60) << k;              // swing .. 60 ms into stance
    EXPECT_EQ(tr.m2[static_cast<std::size_t>(k)], k >= 60 && k < 120) << k;  // 60 .. 120 ms
  }
}

TEST_F(CruseFixture, AppendixTimingUsesSwingAndTheFirstTenthOfTheStroke) {
  auto o = options(dsl::StrokePolicy::EqualStanceDuration);
  o.timing = dsl::CruseTiming::Appendix;
  o.initial_phases = {0.8, 0.3, 0.8, 0.3, 0.8, 0.3};
  const auto paths = test::default_paths(*model_);
  gait::CruseGait g(paths, o);
  const Trace tr = after_touchdown(g, 0, 300);
  for (std::size_t k = 0; k < tr.m1.size(); ++k) {
    EXPECT_FALSE(tr.m1[k]) << k;
    EXPECT_EQ(tr.m2[k], tr.x[k] > paths[0].aep - 0.1 * paths[0].stroke()) << k;
  }
  EXPECT_TRUE(tr.m2.front());
  EXPECT_FALSE(tr.m2.back());
}

// The open question: the section-3.5 strokes (rear 4 in, others 8 in) at one ground
// speed. The rear legs settle into two steps per front/middle cycle from every start.
TEST_F(CruseFixture, SeedStrokesAtOneGroundSpeedGiveTheRearLegsTwoStepsPerCycle) {
  std::mt19937_64 rng(11);
  for (int run = 0; run < 20; ++run) {
    auto o = options(dsl::StrokePolicy::EqualGroundSpeed);
    o.initial_phases = test::random_phases(rng);
    gait::CruseGait g(test::default_paths(*model_), o);
    test::run_ideal(g, 30.0);
    const auto m = analysis::gait_metrics(g.events(), 6, 0.1, 30.0);
    EXPECT_FALSE(m.settled) << run;
    for (int leg = 0; leg < 6; ++leg)
      EXPECT_NEAR(m.legs[static_cast<std::size_t>(leg)].steps_per_cycle, leg % 3 == 2 ? 2.0 : 1.0, 0.1) << run << " leg " << leg;
  }
}

// Runs from a tripod at the default 12 in/s for 20 s, then 40 s at `after`; metrics of both.
std::pair<analysis::GaitMetrics, analysis::GaitMetrics> speed_change(const gait::CruseOptions& o, const std::vector<gait::FootPath>& paths,
                                                             double after) {
  gait::CruseGait g(paths, o);
  test::run_ideal(g, 20.0);
  const auto before = analysis::gait_metrics(g.events(), 6, 0.1, 20.0);
  g.command_speed(after);
  std::vector<double> measured(6);
  for (int i = 0; i < 6; ++i) measured[static_cast<std::size_t>(i)] = g.legs()[static_cast<std::size_t>(i)].target.x();
  for (long k = 20001; k <= 60000; ++k) {
    g.step(static_cast<double>(k) * 1e-3, 1e-3, measured);
    for (int i = 0; i < 6; ++i) measured[static_cast<std::size_t>(i)] = g.legs()[static_cast<std::size_t>(i)].target.x();
  }
  EXPECT_NEAR(g.stance_speed(), after, 1e-12);  // the ramp reached the command
  std::vector<gait::GaitEvent> late;
  for (auto e : g.events())
    if (e.t >= 20.0) {
      e.t -= 20.0;
      late.push_back(e);
    }
  return {before, analysis::gait_metrics(late, 6, 0.1, 40.0)};
}

TEST_F(CruseFixture, FasterCommandShortensThePeriodAndKeepsTheTripod) {
  auto o = options(dsl::StrokePolicy::EqualStanceDuration);
  o.initial_phases = {0.0, 0.5, 0.0, 0.5, 0.0, 0.5};
  const auto [before, after] = speed_change(o, test::default_paths(*model_), 16 * 0.0254);
  ASSERT_TRUE(before.settled);
  EXPECT_TRUE(after.settled);
  EXPECT_LT(after.legs[0].period, before.legs[0].period);
}

TEST_F(CruseFixture, SlowerCommandLengthensThePeriodWithOneStepPerCycleForEveryLeg) {
  auto o = options(dsl::StrokePolicy::EqualStanceDuration);
  o.initial_phases = {0.0, 0.5, 0.0, 0.5, 0.0, 0.5};
  const auto [before, after] = speed_change(o, test::default_paths(*model_), 8 * 0.0254);
  ASSERT_TRUE(before.settled);
  EXPECT_GT(after.legs[0].period, 1.2 * before.legs[0].period);
  for (const auto& l : after.legs) {
    EXPECT_DOUBLE_EQ(l.steps_per_cycle, 1.0);  // coordinated: no leg skips or doubles a step
    EXPECT_NEAR(l.period, after.legs[0].period, 0.02 * after.legs[0].period);
  }
  // At 8 in/s (duty about 2/3) the network walks a back-to-front wave, not a tripod.
  EXPECT_FALSE(after.settled);
}

TEST_F(CruseFixture, PepTargetsAreClampedAndCounted) {
  auto o = options(dsl::StrokePolicy::EqualStanceDuration);
  o.m1 = -6 * 0.0254;  // far beyond the workspace behind every PEP
  o.initial_phases = {0.1, 0.6, 0.1, 0.6, 0.1, 0.6};
  gait::CruseGait g(test::default_paths(*model_), o);
  std::vector<double> measured(6);
  std::int64_t seen = 0;
  for (long k = 1; k <= 10000; ++k) {
    g.step(k * 1e-3, 1e-3, measured);
    for (int i = 0; i < 6; ++i) {
      measured[static_cast<std::size_t>(i)] = g.legs()[static_cast<std::size_t>(i)].target.x();
      const auto& r = (*ranges_)[static_cast<std::size_t>(i)];
      ASSERT_GE(g.pep_target(i), r.lo - 1e-15);
      ASSERT_LE(g.pep_target(i), r.hi + 1e-15);
      ASSERT_GE(g.legs()[static_cast<std::size_t>(i)].target.x(), r.lo - 1e-15);
    }
  }
  for (int i = 0; i < 6; ++i) seen += g.clamp_count(i);
  EXPECT_GT(seen, 0);
}

}  // namespace
}  // namespace blaberus
