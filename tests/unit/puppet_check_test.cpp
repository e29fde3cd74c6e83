// The check a puppet file passes before it may move the robot (ROM + margin, joint speed), the
// interpolation a playback commands between rows, and the walking controller playing a file on a
// plant: its targets, the FK foot targets and the stance it reports.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <numbers>

#include "control/walking_controller.h"
#include "kinematics/forward.h"
#include "puppet/puppet_check.h"
#include "puppet/puppet_playback.h"
#include "seam/mock_plant.h"
#include "test_support.h"

namespace blaberus {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Robot V at mid ROM, `rows` rows at 100 Hz, every joint moving 0.1 deg per row (10 deg/s);
// legs alternate stance and swing row by row.
puppet::PuppetFile mid_rom_file(const model::Model& m, std::size_t rows = 5) {
  auto p = puppet::empty_puppet(m, 100, true);
  for (std::size_t r = 0; r < rows; ++r) {
    for (const auto& leg : m.legs)
      for (const auto& rom : leg.rom) p.q.push_back(rom.mid() + 0.1 * kDeg * static_cast<double>(r));
    for (std::size_t l = 0; l < m.legs.size(); ++l) p.stance.push_back(static_cast<char>((r + l) % 2));
  }
  return p;
}

std::size_t joint_of(const puppet::PuppetFile& p, const std::string& name) {
  return static_cast<std::size_t>(std::find(p.joints.begin(), p.joints.end(), name) - p.joints.begin());
}

double& at(puppet::PuppetFile& p, std::size_t row, const std::string& joint) { return p.q[row * p.joints.size() + joint_of(p, joint)]; }

const puppet::CheckLimits kLimits{.rom_margin = 1 * kDeg, .max_joint_speed = 300 * kDeg};

TEST(PuppetCheck, AFileInsideTheRomAndSlowerThanTheLimitPasses) {
  const auto m = test::robot5();
  const auto p = mid_rom_file(m);
  const auto c = puppet::check_puppet(p, m, kLimits);
  EXPECT_TRUE(c.ok());
  ASSERT_EQ(c.joints.size(), 24u);
  for (const auto& j : c.joints) EXPECT_NEAR(j.peak_speed, 10 * kDeg, 1e-9);
  EXPECT_TRUE(puppet::check_diagnostics(p, c, "walking.puppet").empty());
  EXPECT_NE(puppet::check_report(p, c).find("ok: every joint"), std::string::npos);
}

TEST(PuppetCheck, ATargetBeyondTheRomAndMarginFailsNamingItsRowJointValueAndLimit) {
  const auto m = test::robot5();
  auto p = mid_rom_file(m);
  const auto& rom = m.leg("RF").rom[static_cast<std::size_t>(m.leg("RF").joint_index("cf"))];
  // Inside the margin on rows 1 and 2, beyond it on rows 3 and 4 (steps of at most 1.5 deg: well under the speed limit).
  at(p, 0, "RF.cf") = rom.max - 0.5 * kDeg;
  at(p, 1, "RF.cf") = rom.max + 0.5 * kDeg;
  at(p, 2, "RF.cf") = rom.max + 2 * kDeg;
  at(p, 3, "RF.cf") = rom.max + 1.5 * kDeg;
  at(p, 4, "RF.cf") = rom.max + 0.5 * kDeg;
  const auto c = puppet::check_puppet(p, m, kLimits);
  EXPECT_FALSE(c.ok());
  const auto& jc = c.joints[joint_of(p, "RF.cf")];
  EXPECT_EQ(jc.first_out, 2u);
  EXPECT_EQ(jc.rows_out, 2u);
  EXPECT_EQ(jc.steps_fast, 0u);
  for (const auto& other : c.joints)
    if (other.joint != jc.joint) EXPECT_TRUE(other.ok()) << p.joints[other.joint];
  const auto d = puppet::check_diagnostics(p, c, "walking.puppet");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find(fmt::format("RF.cf at row 3 (t = 0.020 s) is {:.2f} deg, above its ROM", (rom.max + 2 * kDeg) / kDeg)), std::string::npos)
      << d[0].message;
  EXPECT_NE(d[0].message.find(fmt::format("..{:.2f} deg) by more than the margin 1 deg; 2 of 5 rows beyond it", rom.max / kDeg)), std::string::npos) << d[0].message;
  EXPECT_NE(d[0].hint.find("walking.puppet.rom_margin"), std::string::npos);
  // A wider margin lets it pass.
  EXPECT_TRUE(puppet::check_puppet(p, m, {.rom_margin = 2.5 * kDeg, .max_joint_speed = kLimits.max_joint_speed}).ok());
}

TEST(PuppetCheck, AStepFasterThanTheJointSpeedLimitFailsNamingItsRowAndSpeed) {
  const auto m = test::robot5();
  auto p = mid_rom_file(m);
  at(p, 3, "LM.beta") += 4 * kDeg;  // row 3 -> 4: 4.1 deg in 10 ms = 410 deg/s; back down on row 5: 390 deg/s
  const auto c = puppet::check_puppet(p, m, kLimits);
  const auto& jc = c.joints[joint_of(p, "LM.beta")];
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(jc.first_fast, 3u);
  EXPECT_EQ(jc.steps_fast, 2u);
  EXPECT_NEAR(jc.peak_speed, 410 * kDeg, 1e-6);
  EXPECT_EQ(jc.peak_row, 3u);
  const auto d = puppet::check_diagnostics(p, c, "walking.puppet");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("LM.beta at row 4 (t = 0.030 s) steps 4.10 deg from the row before: 410.0 deg/s at 100 Hz, above the limit 300.0 deg/s; 2 steps too fast"),
            std::string::npos)
      << d[0].message;
  EXPECT_NE(puppet::check_report(p, c).find("FAIL: 1 of 24 joints"), std::string::npos);
  // The same motion at 1 kHz... is ten times as fast.
  p.rate = 1000;
  EXPECT_EQ(puppet::check_puppet(p, m, {.rom_margin = kLimits.rom_margin, .max_joint_speed = 3000 * kDeg}).joints[joint_of(p, "LM.beta")].steps_fast, 2u);
  EXPECT_TRUE(puppet::check_puppet(p, m, {.rom_margin = kLimits.rom_margin, .max_joint_speed = 4200 * kDeg}).ok());
}

TEST(PuppetPlayback, InterpolatesBetweenRowsAndHoldsTheEnds) {
  const auto m = test::robot5();
  auto file = std::make_shared<puppet::PuppetFile>(mid_rom_file(m));
  const puppet::PuppetPlayback play(file);
  std::vector<double> q(24);
  const auto row = [&](std::size_t r, std::size_t j) { return file->row(r)[j]; };
  play.targets(0.0, q);
  EXPECT_EQ(q[7], row(0, 7));
  play.targets(0.013, q);  // 30 % of the way from row 2 to row 3
  EXPECT_NEAR(q[7], row(1, 7) + 0.3 * (row(2, 7) - row(1, 7)), 1e-12);
  play.targets(0.02, q);  // on a row
  EXPECT_NEAR(q[7], row(2, 7), 1e-12);
  play.targets(-1.0, q);
  EXPECT_EQ(q[7], row(0, 7));
  play.targets(0.04, q);
  EXPECT_EQ(q[7], row(4, 7));
  play.targets(7.0, q);  // past the end: the last row
  EXPECT_EQ(q[7], row(4, 7));
  EXPECT_FALSE(play.past_end(0.04));
  EXPECT_TRUE(play.past_end(0.041));
  // Stance is the row's at or before t.
  EXPECT_EQ(play.stance(0.0, 1), file->row_stance(0, 1));
  EXPECT_EQ(play.stance(0.019, 1), file->row_stance(1, 1));
  EXPECT_EQ(play.stance(0.02, 1), file->row_stance(2, 1));
  EXPECT_EQ(play.stance(9.0, 1), file->row_stance(4, 1));
}

TEST(PuppetPlayback, TheWalkingControllerPlaysTheFileAtTheControlRateWithFkFootTargets) {
  const auto m = test::robot5();
  auto file = std::make_shared<puppet::PuppetFile>(mid_rom_file(m));
  const seam::Clock clock = seam::Clock::from_hz(1000);
  seam::MockPlant plant(seam::layout_of(m), clock);
  control::WalkingControllerSetup setup;
  setup.model = &m;
  setup.control_dt = clock.tick_seconds();
  setup.puppet = file;
  control::WalkingController ctl(setup, plant.interfaces());
  // Before the first tick: the file's first row, where a plant is opened.
  for (std::size_t j = 0; j < 24; ++j) EXPECT_EQ(ctl.joint_targets()[j], file->row(0)[j]);
  const puppet::PuppetPlayback play(file);
  seam::Sensors sensors(plant.layout());
  seam::Commands cmd(plant.layout());
  std::vector<double> want(24);
  for (int tick = 0; tick <= 60; ++tick) {  // to 20 ms past the file's end
    plant.read(sensors);
    ctl(sensors, cmd);
    plant.write(cmd);
    play.targets(sensors.time.seconds, want);
    for (std::size_t j = 0; j < 24; ++j) ASSERT_NEAR(ctl.joint_targets()[j], want[j], 1e-12) << "tick " << tick << " joint " << j;
    for (std::size_t j = 0; j < 24; ++j) ASSERT_EQ(cmd.joint(static_cast<int>(j)).position, want[j]);
    for (std::size_t l = 0; l < 6; ++l) {
      const auto& leg = m.legs[l];
      const auto fk = kinematics::foot_position(leg, ctl.joint_targets().subspan(static_cast<std::size_t>(leg.first_joint), static_cast<std::size_t>(leg.dof())));
      ASSERT_NEAR((ctl.foot_targets()[l] - fk).norm(), 0.0, 1e-12);
      ASSERT_EQ(ctl.stance(static_cast<int>(l)), play.stance(sensors.time.seconds, l));
    }
    plant.advance(1);
  }
  EXPECT_EQ(ctl.stance_speed(), 0.0);
  EXPECT_TRUE(std::isnan(ctl.pep_target(0)));
  EXPECT_EQ(ctl.playback()->file().rows(), 5u);
  EXPECT_THROW((void)ctl.gait(), RunError);
  EXPECT_THROW(ctl.command_speed(0.1), InputError);
}

TEST(PuppetPlayback, TheControllerRefusesAFileForOtherJoints) {
  const auto m = test::robot5();
  auto p = mid_rom_file(m);
  p.joints[3] = "RF.knee";
  control::WalkingControllerSetup setup;
  setup.model = &m;
  setup.control_dt = 1e-3;
  setup.puppet = std::make_shared<puppet::PuppetFile>(p);
  seam::MockPlant plant(seam::layout_of(m), seam::Clock::from_hz(1000));
  EXPECT_THROW(control::WalkingController(setup, plant.interfaces()), InputError);
}

}  // namespace
}  // namespace blaberus
