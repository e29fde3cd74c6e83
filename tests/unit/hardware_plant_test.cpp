// The hardware plant over a scripted board (no transport): what reaches the wire, the watchdog,
// sensor plausibility, dry runs and the safe state. The loop runs in real time at 1 kHz for a
// fraction of a second; nothing here asserts on how long anything took.
#include <gtest/gtest.h>

#include <deque>

#include "common/errors.h"
#include "plant/hardware_plant.h"
#include "seam/run_loop.h"
#include "test_support.h"

namespace blaberus {
namespace {

using namespace hardware;

// A board whose scans come from the test: `alive` sends the current counts on every poll.
class ScriptedBoard final : public Board {
 public:
  bool alive = true;
  bool answer_open = true;
  std::vector<std::uint16_t> counts = std::vector<std::uint16_t>(96, 0);
  std::vector<std::vector<std::uint16_t>> sent;
  std::vector<bool> estops;
  std::uint64_t seq = 0;
  std::uint16_t status = 0;

  void open(std::chrono::milliseconds) override {
    if (!answer_open) throw RunError("no answer from the scripted board");
  }
  void send_outputs(std::span<const std::uint16_t> duties, bool estop) override {
    sent.emplace_back(duties.begin(), duties.end());
    estops.push_back(estop);
  }
  bool poll_inputs(std::span<std::uint16_t> out, InputScan& scan) override {
    if (!alive) return false;
    std::copy(counts.begin(), counts.end(), out.begin());
    scan.sequence = ++seq;
    scan.status = status;
    return true;
  }
  bool wait_inputs(std::span<std::uint16_t> out, InputScan& scan, std::chrono::steady_clock::time_point) override { return poll_inputs(out, scan); }
  void send_heartbeat() override {}
  int outputs() const override { return 96; }
  int inputs() const override { return 96; }
  int input_bits() const override { return 8; }
  LinkCounters counters() const override { return {}; }
  std::string describe() const override { return "scripted board"; }
};

struct Rig {
  model::Model model = test::robot5();
  seam::PlantLayout layout = seam::layout_of(model);
  ChannelMap map = load_channel_map(test::source_dir() / "hardware/robot5/channel_map.csv", layout);
  ScriptedBoard* board = nullptr;
  std::unique_ptr<HardwarePlant> plant;

  explicit Rig(HardwarePlantOptions o = {}, bool answer = true) {
    auto b = std::make_unique<ScriptedBoard>();
    board = b.get();
    board->answer_open = answer;
    // Every joint mid-scale on both sides, every line vented.
    for (int j = 0; j < 24; ++j) {
      const auto& jc = map.joints[static_cast<std::size_t>(j)];
      board->counts[static_cast<std::size_t>(jc.angle[0])] = 128;
      board->counts[static_cast<std::size_t>(jc.angle[1])] = 127;
      board->counts[static_cast<std::size_t>(jc.pressure[0])] = board->counts[static_cast<std::size_t>(jc.pressure[1])] = 19;
    }
    o.fifo = o.lock_memory = false;
    o.connect_timeout = std::chrono::milliseconds(100);
    o.guard.joints.assign(24, {-10.0, 10.0, 1.0});
    o.guard.max_line_pressure = 1e7;
    ChannelCalibration cal(std::vector<model::AdcMap>(24, model::AdcMap{128, 100}),
                           load_pressure_calibration(test::source_dir() / "hardware/robot5/pressure_calibration.csv", layout), 8, 101325.0);
    plant = std::make_unique<HardwarePlant>(layout, map, std::move(cal), std::move(b), o);
  }

  // Runs `seconds` with every joint asking for `duties`.
  seam::RunResult run(double seconds, std::array<double, 4> duties, const std::function<void(int)>& each_step = {}) {
    EXPECT_EQ(plant->open(), "");
    seam::RunLoop loop(*plant, plant->clock().rate_from_ticks("control period", 1));
    seam::RunOptions ro;
    ro.duration = plant->clock().ticks("duration", seconds);
    int step = 0;
    return loop.run(ro, [&](const seam::Sensors&, seam::Commands& c) {
      if (each_step) each_step(step);
      ++step;
      for (int j = 0; j < c.joint_count(); ++j) c.set_duties(j, duties);
    });
  }
};

TEST(HardwarePlant, DeclaresValveDutiesInAnglesAndPressuresOutNoVelocity) {
  const auto d = HardwarePlant::declaration(seam::layout_of(test::robot5()));
  EXPECT_TRUE(d.accepts[0].contains(seam::CommandInterface::ValveDuty));
  EXPECT_FALSE(d.accepts[0].contains(seam::CommandInterface::Position));
  EXPECT_TRUE(d.measures[0].contains(seam::JointSensor::Angle));
  EXPECT_TRUE(d.measures[0].contains(seam::JointSensor::FlexorPressure));
  EXPECT_FALSE(d.measures[0].contains(seam::JointSensor::Velocity));
}

TEST(HardwarePlant, TheWireNeverOpensInletAndOutletTogetherAndEndsClosed) {
  Rig r;
  const auto result = r.run(0.05, {0.9, 0.6, 0.2, 0.0});
  EXPECT_TRUE(result.ok()) << result.summary();
  ASSERT_GT(r.board->sent.size(), 10u);
  for (std::size_t k = 0; k + 3 < r.board->sent.size(); ++k) {
    const auto& f = r.board->sent[k];
    for (int v = 0; v < 96; v += 2) {
      const int in = r.map.output_of_valve[static_cast<std::size_t>(v)], out = r.map.output_of_valve[static_cast<std::size_t>(v + 1)];
      ASSERT_FALSE(f[static_cast<std::size_t>(in)] > 0 && f[static_cast<std::size_t>(out)] > 0) << "frame " << k;
    }
  }
  // A middle frame carries the net flow: flexor inlet 0.9 - 0.6.
  const auto& mid = r.board->sent[r.board->sent.size() / 2];
  EXPECT_NEAR(mid[0] / double(kDutyFull), 0.3, 1e-4);
  // The run ends in the safe state: every valve closed, estop set, repeated.
  for (std::size_t k = r.board->sent.size() - 3; k < r.board->sent.size(); ++k) {
    EXPECT_TRUE(r.board->estops[k]);
    for (const auto d : r.board->sent[k]) ASSERT_EQ(d, 0);
  }
}

TEST(HardwarePlant, ReadsFusedAnglesAndCalibratedPressures) {
  Rig r;
  r.board->counts[static_cast<std::size_t>(r.map.joints[3].angle[0])] = 148;        // 0.2 rad on side a
  r.board->counts[static_cast<std::size_t>(r.map.joints[3].angle[1])] = 255 - 138;  // 0.1 rad on side b
  r.board->counts[static_cast<std::size_t>(r.map.joints[3].pressure[0])] = 100;
  seam::Sensors s(r.layout);
  r.run(0.01, {0, 0, 0, 0});
  r.plant->read(s);
  EXPECT_NEAR(*s.joint(3).angle, 0.15, 1e-12);
  EXPECT_NEAR((*s.joint(3).flexor_pressure - 101325.0) / 6894.757293168, 0.3712 * 100 - 6.9159, 1e-9);
  EXPECT_FALSE(s.joint(3).velocity.has_value());
}

TEST(HardwarePlant, ABoardThatFallsSilentTripsTheWatchdogAndTheValvesClose) {
  HardwarePlantOptions o;
  o.watchdog = 0.02;
  Rig r(o);
  const auto result = r.run(1.0, {0.5, 0, 0, 0.5}, [&](int step) {
    if (step == 30) r.board->alive = false;
  });
  ASSERT_EQ(result.status, seam::RunStatus::Faulted) << result.summary();
  EXPECT_NE(result.faults.front().message.find("watchdog: no valid sensor frame"), std::string::npos) << result.faults.front().message;
  // It stopped after the watchdog time, not at the end of the second it was asked to run.
  EXPECT_GT(result.end, 30);
  EXPECT_LT(result.end, 900);
  EXPECT_TRUE(r.board->estops.back());
  for (const auto d : r.board->sent.back()) EXPECT_EQ(d, 0);
}

TEST(HardwarePlant, AStuckSensorStopsTheRunNamingTheChannel) {
  Rig r;
  const int c = r.map.find_input("RM.cf.angle.b");
  const auto result = r.run(1.0, {0, 0, 0, 0}, [&](int step) {
    if (step == 10) r.board->counts[static_cast<std::size_t>(c)] = 0;
  });
  ASSERT_EQ(result.status, seam::RunStatus::Faulted);
  EXPECT_NE(result.faults.front().message.find("RM.cf.angle.b"), std::string::npos) << result.faults.front().message;
}

TEST(HardwarePlant, TheBoardsOwnEstopStopsTheRun) {
  Rig r;
  const auto result = r.run(1.0, {0, 0, 0, 0}, [&](int step) {
    if (step == 5) r.board->status = kBoardEstop;
  });
  ASSERT_EQ(result.status, seam::RunStatus::Faulted);
  EXPECT_NE(result.faults.front().message.find("emergency stop"), std::string::npos);
}

TEST(HardwarePlant, DryRunSendsOnlyClosedValvesAndKeepsWhatItWouldHaveSent) {
  HardwarePlantOptions o;
  o.dry_run = true;
  Rig r(o);
  std::vector<double> would;
  const auto result = r.run(0.03, {0.4, 0, 0, 0.7}, [&](int step) {
    if (step == 20) would.assign(r.plant->sent_duties().begin(), r.plant->sent_duties().end());
  });
  EXPECT_TRUE(result.ok());
  for (const auto& f : r.board->sent)
    for (const auto d : f) ASSERT_EQ(d, 0);
  ASSERT_FALSE(would.empty());
  EXPECT_NEAR(would[0], 0.4, 1e-12);
  EXPECT_NEAR(would[3], 0.7, 1e-12);
}

TEST(HardwarePlant, VentingSafeStateOpensEveryOutlet) {
  HardwarePlantOptions o;
  o.safe_mode = seam::SafeStateMode::Vent;
  Rig r(o);
  r.run(0.01, {0.3, 0, 0, 0});
  const auto& last = r.board->sent.back();
  for (int v = 0; v < 96; ++v) EXPECT_EQ(last[static_cast<std::size_t>(r.map.output_of_valve[static_cast<std::size_t>(v)])], v % 2 ? kDutyFull : 0);
}

TEST(HardwarePlant, ABoardThatDoesNotAnswerFailsAtOpen) {
  Rig r({}, false);
  EXPECT_THROW(r.plant->open(), RunError);
}

}  // namespace
}  // namespace blaberus
