// Compiling the robot file's pneumatics: counts and orders, several muscles on one line, a
// muscle across two joints, reach warnings, the offline reflex pressures and input errors.
#include <gtest/gtest.h>

#include <cmath>

#include "pneumatics/system.h"
#include "pneumatics/torque_capacity.h"
#include "pneumatics_test_robot.h"

namespace blaberus::pneumatics {
namespace {

using test::mid_rom;
using test::pneumatic_robot5;

int joint_named(const PneumaticModel& pm, const std::string& name) {
  for (int j = 0; j < pm.joint_count(); ++j)
    if (pm.joints[static_cast<std::size_t>(j)].name == name) return j;
  return -1;
}

TEST(PneumaticModel, RobotVHasTwoLinesPerJointAndFourValves) {
  const auto r = pneumatic_robot5();
  EXPECT_EQ(r.pm.joint_count(), 24);
  EXPECT_EQ(r.pm.line_count(), 48);
  EXPECT_EQ(r.pm.valve_count(), r.model.valve_count());
  // the middle and rear CF joints carry a second extensor on their extensor line
  EXPECT_EQ(r.pm.muscle_count(), 48 + 4);
  EXPECT_EQ(r.pm.lines[2 * 3].name, "RF.cf.flexor");
  EXPECT_EQ(r.pm.lines[2 * 3 + 1].name, "RF.cf.extensor");
  EXPECT_NEAR(r.pm.supply.regulator_absolute - r.pm.atmosphere, 90 * 6894.757293168361, 1e-6);  // gauge + ambient
  EXPECT_TRUE(r.pm.reach_warnings.empty()) << r.pm.reach_warnings.front();
}

TEST(PneumaticModel, TwoMusclesOnOneLineShareItsPressureAndAddTheirTorque) {
  const auto r = pneumatic_robot5(dsl::ForceModelKind::Sarosi, test::without_buckling);  // the vented flexor gives nothing
  const auto& pm = r.pm;
  const int j = joint_named(pm, "RM.cf");
  ASSERT_GE(j, 0);
  const auto& ext = pm.lines[static_cast<std::size_t>(2 * j + 1)];
  ASSERT_EQ(ext.muscles.size(), 2u);
  const auto q = mid_rom(pm);
  std::vector<double> p(pm.lines.size(), 0.0);
  p[static_cast<std::size_t>(2 * j + 1)] = 3e5;
  auto s = initial_state(pm, q, p);
  std::vector<double> tau(pm.joints.size());
  joint_torques(pm, s, q, tau);
  // one muscle's torque, by hand
  std::vector<double> one(pm.joints.size(), 0.0);
  const auto& m = ext.muscles[0];
  add_muscle_torque(m, muscle_force(pm.types[0], pm.force_model, 3e5, muscle_contraction(m, q.data())), q.data(), one.data());
  EXPECT_NEAR(tau[static_cast<std::size_t>(j)], 2 * one[static_cast<std::size_t>(j)], 1e-9);
  EXPECT_LT(tau[static_cast<std::size_t>(j)] * pm.joints[static_cast<std::size_t>(j)].flexion, 0.0);  // extension
  // the line's volume holds both muscles
  EXPECT_NEAR(line_volume(pm, ext, q.data()),
              ext.dead_volume + 2 * muscle_volume(pm.types[0], pm.force_model, m.l0, muscle_contraction(m, q.data())), 1e-15);
}

// The seed's front beta (10.3.3): the extensor mounted on a smaller moment arm than the flexor.
void front_beta_arms_differ(dsl::RobotConfig& c) {
  auto& beta = c.pneumatics->joints["front"]["beta"];
  beta.flexor.moment_arm = dsl::inches(1.0);
  beta.extensor.moment_arm = dsl::inches(0.5);
}

TEST(PneumaticModel, FlexorAndExtensorOfAJointCanHaveTheirOwnMomentArms) {
  const auto base = pneumatic_robot5(dsl::ForceModelKind::Sarosi, test::without_buckling);
  const auto arms = pneumatic_robot5(dsl::ForceModelKind::Sarosi, [](dsl::RobotConfig& c) {
    test::without_buckling(c);
    front_beta_arms_differ(c);
  });
  const int j = joint_named(arms.pm, "RF.beta");
  ASSERT_GE(j, 0);
  const auto& flex = arms.pm.lines[static_cast<std::size_t>(2 * j)].muscles[0];
  const auto& ext = arms.pm.lines[static_cast<std::size_t>(2 * j + 1)].muscles[0];
  EXPECT_DOUBLE_EQ(flex.spans[0].moment_arm, 0.0254);
  EXPECT_DOUBLE_EQ(ext.spans[0].moment_arm, 0.0127);
  // The joint's own moment_arm is the shorthand for both: untouched joints keep it.
  const int cf = joint_named(arms.pm, "RF.cf");
  EXPECT_DOUBLE_EQ(arms.pm.lines[static_cast<std::size_t>(2 * cf + 1)].muscles[0].spans[0].moment_arm,
                   base.pm.lines[static_cast<std::size_t>(2 * cf + 1)].muscles[0].spans[0].moment_arm);
  // The same tension turns the joint half as hard through the extensor's half arm, and its
  // length changes half as fast with the angle.
  const auto q = mid_rom(arms.pm);
  std::vector<double> tf(arms.pm.joints.size(), 0.0), te(arms.pm.joints.size(), 0.0);
  add_muscle_torque(flex, 100.0, q.data(), tf.data());
  add_muscle_torque(ext, 100.0, q.data(), te.data());
  EXPECT_NEAR(std::abs(te[static_cast<std::size_t>(j)]), 0.5 * std::abs(tf[static_cast<std::size_t>(j)]) *
                  std::cos(q[static_cast<std::size_t>(j)] - ext.spans[0].reference) / std::cos(q[static_cast<std::size_t>(j)] - flex.spans[0].reference), 1e-12);
  EXPECT_LT(tf[static_cast<std::size_t>(j)] * te[static_cast<std::size_t>(j)], 0.0);
  auto dq = q;
  dq[static_cast<std::size_t>(j)] += 1e-4;
  const double flex_rate = muscle_contraction(flex, dq.data()) - muscle_contraction(flex, q.data());
  const double ext_rate = muscle_contraction(ext, dq.data()) - muscle_contraction(ext, q.data());
  EXPECT_NEAR(std::abs(ext_rate / flex_rate), 0.5, 1e-3);
}

TEST(PneumaticModel, TorqueCapacityIsOneLineAtTheSupplyAndScalesWithTheMomentArm) {
  const auto base = pneumatic_robot5(dsl::ForceModelKind::Sarosi, test::without_buckling);
  const auto doubled = pneumatic_robot5(dsl::ForceModelKind::Sarosi, [](dsl::RobotConfig& c) {
    test::without_buckling(c);
    auto& beta = c.pneumatics->joints["front"]["beta"];
    beta.flexor.moment_arm = dsl::inches(2.0);  // the joint's 1 in, doubled on both lines
    beta.extensor.moment_arm = dsl::inches(2.0);
  });
  const int j = joint_named(base.pm, "RF.beta");
  ASSERT_GE(j, 0);
  // At the reference angle every muscle sits at its reference contraction whatever its arm: the
  // force is the same and the torque doubles exactly.
  auto q = mid_rom(base.pm);
  q[static_cast<std::size_t>(j)] = base.pm.lines[static_cast<std::size_t>(2 * j)].muscles[0].spans[0].reference;
  const auto c1 = torque_capacity(base.pm, q), c2 = torque_capacity(doubled.pm, q);
  const auto& a = c1[static_cast<std::size_t>(j)];
  const auto& b = c2[static_cast<std::size_t>(j)];
  EXPECT_GT(a.toward_positive, 1.0);
  EXPECT_LT(a.toward_negative, -1.0);
  EXPECT_NEAR(b.toward_positive, 2 * a.toward_positive, 1e-9 * a.toward_positive);
  EXPECT_NEAR(b.toward_negative, 2 * a.toward_negative, 1e-9 * -a.toward_negative);
  // By hand: the flexor alone at the regulator pressure.
  const double supply = base.pm.supply.regulator_absolute - base.pm.atmosphere;
  const auto& flex = base.pm.lines[static_cast<std::size_t>(2 * j)].muscles[0];
  std::vector<double> tau(base.pm.joints.size(), 0.0);
  add_muscle_torque(flex, muscle_force(base.pm.types[0], base.pm.force_model, supply, muscle_contraction(flex, q.data())), q.data(), tau.data());
  EXPECT_NEAR(std::max(a.toward_positive, -a.toward_negative) , std::max(tau[static_cast<std::size_t>(j)], -tau[static_cast<std::size_t>(j)]), 1e-9);
  // The weakest angle of the ROM gives no more than the pose inside it.
  EXPECT_LE(a.weakest_positive, a.toward_positive + 1e-12);
  EXPECT_GE(a.weakest_negative, a.toward_negative - 1e-12);
  EXPECT_DOUBLE_EQ(capacity_use(0.5 * a.toward_positive, a.toward_positive, a.toward_negative), 0.5);
  EXPECT_DOUBLE_EQ(capacity_use(2 * a.toward_negative, a.toward_positive, a.toward_negative), 2.0);
  EXPECT_EQ(capacity_use(0, a.toward_positive, a.toward_negative), 0.0);
}

void add_two_joint_muscle(dsl::RobotConfig& c) {
  auto& m = c.pneumatics->joints["front"]["cf"].flexor.muscles[0];
  m.also_spans.push_back({"ft", dsl::inches(0.5), dsl::degrees(0), dsl::Flexion::Positive});
}

TEST(PneumaticModel, AMuscleAcrossTwoJointsDependsOnBothAndDrivesBoth) {
  const auto r = pneumatic_robot5(dsl::ForceModelKind::Sarosi, add_two_joint_muscle);
  const auto& pm = r.pm;
  const int cf = joint_named(pm, "RF.cf"), ft = joint_named(pm, "RF.ft");
  const auto& m = pm.lines[static_cast<std::size_t>(2 * cf)].muscles[0];
  ASSERT_EQ(m.spans.size(), 2u);
  EXPECT_EQ(m.spans[1].joint, ft);
  auto q = mid_rom(pm);
  const double h0 = muscle_contraction(m, q.data());
  q[static_cast<std::size_t>(ft)] += 0.2;
  const double h1 = muscle_contraction(m, q.data());
  EXPECT_NEAR(h1 - h0, 0.0127 * (std::sin(0.2 + q[static_cast<std::size_t>(ft)] - 0.2) - std::sin(q[static_cast<std::size_t>(ft)] - 0.2)) / m.l0, 1e-12);
  std::vector<double> p(pm.lines.size(), 0.0);
  p[static_cast<std::size_t>(2 * cf)] = 4e5;
  auto s = initial_state(pm, q, p);
  std::vector<double> tau(pm.joints.size());
  joint_torques(pm, s, q, tau);
  EXPECT_GT(tau[static_cast<std::size_t>(cf)], 0.0);
  EXPECT_GT(tau[static_cast<std::size_t>(ft)], 0.0);
  // mirrored on the left leg
  const int lft = joint_named(pm, "LF.ft");
  std::vector<double> pl(pm.lines.size(), 0.0);
  pl[static_cast<std::size_t>(2 * joint_named(pm, "LF.cf"))] = 4e5;
  auto ql = mid_rom(pm);
  auto sl = initial_state(pm, ql, pl);
  joint_torques(pm, sl, ql, tau);
  EXPECT_LT(tau[static_cast<std::size_t>(lft)], 0.0);
}

TEST(PneumaticModel, TwoJointMuscleInTheRobotFileParses) {
  const auto loaded = dsl::load_scenario(test::source_dir() / "tests/data/pneumatics/two_joint_muscle.yaml");
  const auto& muscles = loaded.scenario.robot.pneumatics->joints.at("front").at("cf").flexor.muscles;
  ASSERT_EQ(muscles.size(), 1u);
  ASSERT_EQ(muscles[0].also_spans.size(), 1u);
  EXPECT_EQ(muscles[0].also_spans[0].joint, "ft");
  EXPECT_NEAR(muscles[0].also_spans[0].moment_arm.si, 0.0127, 1e-12);
}

TEST(PneumaticModel, AJointWhoseMusclesCannotCoverItsRomIsReported) {
  const auto r = pneumatic_robot5(dsl::ForceModelKind::Sarosi, [](dsl::RobotConfig& c) {
    auto& cf = c.pneumatics->joints["front"]["cf"];
    cf.moment_arm = dsl::inches(2.5);  // the 5 in muscles cannot take a 50 deg swing on 2.5 in
  });
  int reported = 0;
  for (const auto& w : r.pm.reach_warnings) {
    if (w.find("joint RF.cf:") != std::string::npos || w.find("joint LF.cf:") != std::string::npos) {
      ++reported;
      EXPECT_NE(w.find("reach only"), std::string::npos) << w;
      EXPECT_TRUE(w.find("contraction") != std::string::npos || w.find("stretched") != std::string::npos) << w;
    }
  }
  EXPECT_EQ(reported, 2);
}

TEST(PneumaticModel, ReflexPressuresAreComputedOfflineAndKeepTheTension) {
  const auto r = pneumatic_robot5();
  const auto& pm = r.pm;
  for (int j = 0; j < pm.joint_count(); ++j) {
    const auto& act = pm.joints[static_cast<std::size_t>(j)];
    for (int role = 0; role < 2; ++role) {
      const auto& line = pm.lines[static_cast<std::size_t>(2 * j + role)];
      ASSERT_GT(line.reflex_pressure_gauge, 0.0) << line.name;
      ASSERT_LT(line.reflex_pressure_gauge, pm.supply.regulator_absolute - pm.atmosphere) << line.name;
      // every muscle keeps at least the reflex tension anywhere in the ROM (others at mid)
      auto q = mid_rom(pm);
      for (int k = 0; k <= 20; ++k) {
        q[static_cast<std::size_t>(j)] = act.rom_min + (act.rom_max - act.rom_min) * k / 20.0;
        for (const auto& m : line.muscles)
          EXPECT_GE(muscle_force(pm.types[0], pm.force_model, line.reflex_pressure_gauge, muscle_contraction(m, q.data())), pm.reflex_tension - 1e-6)
              << line.name;
      }
    }
  }
}

TEST(PneumaticModel, BadReferencesAreInputErrorsNamingTheKey) {
  auto expect_error = [](void (*edit)(dsl::RobotConfig&), const std::string& key, const std::string& words) {
    try {
      (void)pneumatic_robot5(dsl::ForceModelKind::Sarosi, edit);
      ADD_FAILURE() << "accepted; expected " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_error([](dsl::RobotConfig& c) { c.pneumatics->joints["front"].erase("ft"); }, "robot.pneumatics.joints.front",
               "no actuation for joint 'ft'");
  expect_error([](dsl::RobotConfig& c) { c.pneumatics->joints["front"]["cf"].flexor.muscles.clear(); },
               "robot.pneumatics.joints.front.cf.flexor.muscles", "at least one muscle");
  expect_error([](dsl::RobotConfig& c) { c.pneumatics->joints["rear"]["gamma"] = c.pneumatics->joints["rear"]["cf"]; },
               "robot.pneumatics.joints.rear.gamma", "has no joint 'gamma'");
  expect_error([](dsl::RobotConfig& c) { c.pneumatics->joints["front"]["cf"].flexor.muscles[0].also_spans.push_back({"tarsus", {0.01}, {}, {}}); },
               "also_spans[0].joint", "no joint 'tarsus'");
  expect_error([](dsl::RobotConfig& c) { c.pneumatics->muscle_types["dmsp20"].sarosi.reset(); }, "robot.pneumatics.muscle_types.dmsp20",
               "no sarosi coefficients");
  expect_error([](dsl::RobotConfig& c) { c.pneumatics->joints["front"]["cf"].moment_arm = dsl::inches(0); },
               "robot.pneumatics.joints.front.cf.flexor.muscles[0]", "no moment arm");
}

}  // namespace
}  // namespace blaberus::pneumatics
