// Actuator capacity in ground walking (seed 10.4): at logged poses after settling, the static
// torque of the feet in contact against the pair's capacity at that pose. Known cases: three feet
// need more of the worst joint than six; no foot down is a reason, not a number; the pose's own
// capacity and inverse statics reproduce the peak.
#include <gtest/gtest.h>

#include <cmath>

#include "model/pose.h"
#include "pneumatics/torque_capacity.h"
#include "pneumatics_test_robot.h"
#include "sim/inverse_statics.h"
#include "tasks/walking_capacity.h"

namespace blaberus {
namespace {

// A trace holding the standing pose for 2 s at 100 Hz; `down` picks the feet in contact.
analysis::WalkingTrace standing_trace(const model::Model& m, const std::vector<char>& down) {
  analysis::WalkingTrace tr;
  const auto pose = model::load_pose(m, test::source_dir() / "scenarios/poses/standing.yaml").joint_vector();
  for (const auto& leg : m.legs) {
    tr.leg_names.push_back(leg.name);
    for (const auto& j : leg.joints) {
      tr.joint_names.push_back(leg.name + "." + j);
      tr.joint_leg.push_back(leg.index);
    }
  }
  tr.q.assign(pose.size(), {});
  tr.stance.assign(m.legs.size(), {});
  tr.foot_contact.assign(m.legs.size(), {});
  for (int k = 0; k <= 200; ++k) {
    tr.t.push_back(k / 100.0);
    for (std::size_t j = 0; j < pose.size(); ++j) tr.q[j].push_back(pose[j]);
    for (std::size_t l = 0; l < m.legs.size(); ++l) {
      tr.stance[l].push_back(1);  // commanded stance everywhere: contact must win
      tr.foot_contact[l].push_back(down[l]);
    }
  }
  tr.settle = 0.5;
  return tr;
}

TEST(WalkingCapacity, ATripodNeedsMoreThanSixFeetAndThePeakIsThePosesOwn) {
  const auto r = test::pneumatic_robot5();
  const auto rd = sim::robot_dynamics(r.model);
  const std::vector<char> six(6, 1), tripod{1, 0, 1, 0, 1, 0};
  const auto all = tasks::walking_capacity(r.model, rd, r.pm, standing_trace(r.model, six), 9.80665);
  const auto three = tasks::walking_capacity(r.model, rd, r.pm, standing_trace(r.model, tripod), 9.80665);
  ASSERT_FALSE(all.contains("reason")) << all.dump();
  // Poses every 0.05 s from 0.5 s to 2 s.
  EXPECT_EQ(all["poses"].get<int>(), 31);
  EXPECT_GT(three["worst_use"].get<double>(), all["worst_use"].get<double>());
  // The peak of a held pose is that pose's use, computed directly.
  const auto q = model::load_pose(r.model, test::source_dir() / "scenarios/poses/standing.yaml").joint_vector();
  const auto load = sim::static_load(r.model, rd, q, tripod, 1.0, 9.80665);
  const auto cap = pneumatics::torque_capacity(r.pm, q, 2);
  for (std::size_t j = 0; j < q.size(); ++j) {
    const auto& e = three["joints"][j];
    const double use = pneumatics::capacity_use(load.torque[j], cap[j].toward_positive, cap[j].toward_negative);
    if (std::isfinite(use)) EXPECT_NEAR(e["peak_use"].get<double>(), use, 1e-12) << e.dump();
    EXPECT_NEAR(e["peak_needed_Nm"].get<double>(), use > 0 ? load.torque[j] : 0.0, 1e-12) << e.dump();
  }
  int short_count = 0;
  for (const auto& e : three["joints"]) short_count += !e["peak_use"].is_null() && e["peak_use"].get<double>() > 1;
  EXPECT_EQ(three["short"].get<int>(), short_count);
}

TEST(WalkingCapacity, NoFootDownGivesAReason) {
  const auto r = test::pneumatic_robot5();
  const auto out = tasks::walking_capacity(r.model, sim::robot_dynamics(r.model), r.pm, standing_trace(r.model, std::vector<char>(6, 0)), 9.80665);
  EXPECT_TRUE(out.contains("reason")) << out.dump();
}

}  // namespace
}  // namespace blaberus
