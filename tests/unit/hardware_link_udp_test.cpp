// The framed link end to end over UDP on 127.0.0.1: a controller (FramedBoard) and a board
// (BoardEndpoint) in one process. Handshake, commands and scans arrive exactly; frames from
// another port, with another key, replayed, or captured before a restart of either side are
// counted and never applied.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <thread>
#include <vector>

#include "common/errors.h"
#include "hardware_link_support.h"
#include "link/board_factory.h"
#include "link/faulty_channel.h"
#include "link/udp_channel.h"

namespace blaberus::hardware {
namespace {

using namespace hardware::testing;

constexpr int kOutputs = 6;
constexpr int kInputs = 5;
constexpr int kBits = 12;

// Two free ports, found by binding both at once and letting them go.
std::pair<int, int> two_free_ports() {
  int fds[2];
  int ports[2];
  for (int i = 0; i < 2; ++i) {
    fds[i] = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fds[i], reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fds[i], reinterpret_cast<sockaddr*>(&a), &len);
    ports[i] = ntohs(a.sin_port);
  }
  ::close(fds[0]);
  ::close(fds[1]);
  return {ports[0], ports[1]};
}

std::vector<std::uint8_t> frame_bytes_of(FrameType type, std::uint64_t session, std::uint32_t seq,
                                         const std::vector<std::uint16_t>& values, const LinkKey& key) {
  std::vector<std::uint8_t> out(wire::kMaxFrameBytes);
  out.resize(encode_frame(out, type, session, seq, 0, values, key));
  return out;
}

class HardwareLinkUdp : public ::testing::Test {
 protected:
  void SetUp() override { std::tie(controller_port_, board_port_) = two_free_ports(); }

  UdpConfig board_side() const { return {"127.0.0.1", board_port_, "127.0.0.1", controller_port_}; }
  UdpConfig controller_side() const { return {"127.0.0.1", controller_port_, "127.0.0.1", board_port_}; }

  std::unique_ptr<BoardEndpoint> make_endpoint(const LinkKey& key, int outputs = kOutputs) {
    auto faulty = std::make_unique<FaultyChannel>(std::make_unique<UdpChannel>(board_side()));
    board_faults_ = faulty.get();
    return std::make_unique<BoardEndpoint>(std::move(faulty), key, outputs, kInputs, kBits);
  }
  std::unique_ptr<FramedBoard> make_controller(const LinkKey& key) {
    auto faulty = std::make_unique<FaultyChannel>(std::make_unique<UdpChannel>(controller_side()));
    controller_faults_ = faulty.get();
    return std::make_unique<FramedBoard>(std::move(faulty), key, kOutputs, kInputs, kBits);
  }

  static std::vector<std::uint16_t> duties(std::uint16_t base) {
    std::vector<std::uint16_t> d(kOutputs);
    for (int i = 0; i < kOutputs; ++i) d[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(base + 1000 * i);
    d.back() = kDutyFull;
    return d;
  }
  static std::vector<std::uint16_t> counts(std::uint16_t base) {
    std::vector<std::uint16_t> c(kInputs);
    for (int i = 0; i < kInputs; ++i) c[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(base + i);
    return c;
  }

  LinkKey key_ = LinkKey::generate();
  int controller_port_ = 0, board_port_ = 0;
  FaultyChannel* board_faults_ = nullptr;
  FaultyChannel* controller_faults_ = nullptr;
  std::vector<std::uint16_t> in_ = std::vector<std::uint16_t>(kInputs);
  InputScan scan_;
  BoardEndpoint::Command cmd_;
};

TEST_F(HardwareLinkUdp, HandshakeThenCommandsAndScansArriveExactly) {
  auto endpoint = make_endpoint(key_);
  auto board = make_controller(key_);
  EXPECT_FALSE(endpoint->in_session());
  connect(*board, *endpoint);
  EXPECT_TRUE(endpoint->in_session());
  EXPECT_NE(board->session_id(), 0u);
  EXPECT_EQ(board->session_id(), endpoint->session_id());
  EXPECT_EQ(board->describe(), "udp 127.0.0.1:" + std::to_string(board_port_));

  board->send_outputs(duties(7), false);
  ASSERT_TRUE(next_command(*endpoint, cmd_));
  EXPECT_EQ(cmd_.duties, duties(7));
  EXPECT_FALSE(cmd_.estop);
  EXPECT_EQ(cmd_.sequence, 1u);
  board->send_outputs(duties(9), true);
  ASSERT_TRUE(next_command(*endpoint, cmd_));
  EXPECT_EQ(cmd_.duties, duties(9));
  EXPECT_TRUE(cmd_.estop);
  EXPECT_EQ(cmd_.sequence, 2u);

  endpoint->send_inputs(counts(300), wire::kStatusWatchdogTripped);
  ASSERT_TRUE(board->wait_inputs(in_, scan_, Clock::now() + 1s));
  EXPECT_EQ(in_, counts(300));
  EXPECT_EQ(scan_.sequence, 1u);
  EXPECT_EQ(scan_.status, wire::kStatusWatchdogTripped);
  EXPECT_FALSE(board->poll_inputs(in_, scan_));  // nothing newer

  endpoint->send_heartbeat();
  board->send_heartbeat();
  EXPECT_FALSE(board->wait_inputs(in_, scan_, Clock::now() + 200ms));  // a heartbeat is not a scan
  EXPECT_FALSE(endpoint->poll(cmd_, Clock::now() + 200ms));
  EXPECT_EQ(board->counters().heartbeats, 1u);
  EXPECT_EQ(endpoint->counters().heartbeats, 1u);
  EXPECT_EQ(board->counters().malformed + board->counters().bad_mac + board->counters().replayed, 0u);
  EXPECT_EQ(endpoint->counters().dropped(), 0u);
  EXPECT_TRUE(every_frame_counted_once(board->counters()));
  EXPECT_TRUE(every_frame_counted_once(endpoint->counters()));
}

TEST_F(HardwareLinkUdp, TheNewestScanWinsAndTheOlderIsSuperseded) {
  auto endpoint = make_endpoint(key_);
  auto board = make_controller(key_);
  connect(*board, *endpoint);
  endpoint->send_inputs(counts(1), 0);
  endpoint->send_inputs(counts(2), 0);
  std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(board->poll_inputs(in_, scan_));
  EXPECT_EQ(in_, counts(2));
  EXPECT_EQ(scan_.sequence, 2u);
  EXPECT_EQ(board->counters().superseded, 1u);
}

TEST_F(HardwareLinkUdp, ADatagramFromAnotherPortIsDroppedUnread) {
  auto endpoint = make_endpoint(key_);
  auto board = make_controller(key_);
  connect(*board, *endpoint);
  // Valid in every other way: the right key, this session, a fresh sequence number.
  const auto frame = frame_bytes_of(FrameType::Sensor, board->session_id(), 1000, counts(50), key_);
  UdpChannel third({"127.0.0.1", 0, "127.0.0.1", controller_port_});
  ASSERT_NE(third.local_port(), board_port_);
  const auto received_before = board->counters().received;
  third.send(frame);
  EXPECT_FALSE(board->wait_inputs(in_, scan_, Clock::now() + 200ms));
  EXPECT_EQ(board->counters().wrong_peer, 1u);
  EXPECT_EQ(board->counters().received, received_before);
  EXPECT_TRUE(every_frame_counted_once(board->counters()));
  // The same bytes from the board's own port are taken: only the sender was wrong.
  board_faults_->send_raw(frame);
  ASSERT_TRUE(board->wait_inputs(in_, scan_, Clock::now() + 1s));
  EXPECT_EQ(scan_.sequence, 1000u);
  EXPECT_EQ(in_, counts(50));
}

TEST_F(HardwareLinkUdp, AnotherKeyFailsTheMacBothWays) {
  {
    auto endpoint = make_endpoint(LinkKey::generate());
    auto board = make_controller(key_);
    EXPECT_THROW(connect(*board, *endpoint, 300ms), RunError);
    EXPECT_GE(endpoint->counters().bad_mac, 1u);
    EXPECT_FALSE(endpoint->in_session());
  }
  auto endpoint = make_endpoint(key_);
  auto board = make_controller(key_);
  connect(*board, *endpoint);
  board_faults_->send_raw(frame_bytes_of(FrameType::Sensor, board->session_id(), 77, counts(5), LinkKey::generate()));
  EXPECT_FALSE(board->wait_inputs(in_, scan_, Clock::now() + 200ms));
  EXPECT_EQ(board->counters().bad_mac, 1u);
}

TEST_F(HardwareLinkUdp, AFrameSentAgainIsReplayedBothWays) {
  auto endpoint = make_endpoint(key_);
  auto board = make_controller(key_);
  connect(*board, *endpoint);
  board_faults_->record(true);
  controller_faults_->record(true);
  endpoint->send_inputs(counts(10), 0);
  ASSERT_TRUE(board->wait_inputs(in_, scan_, Clock::now() + 1s));
  board->send_outputs(duties(10), false);
  ASSERT_TRUE(next_command(*endpoint, cmd_));

  board_faults_->send_raw(board_faults_->recorded().back());
  EXPECT_FALSE(board->wait_inputs(in_, scan_, Clock::now() + 200ms));
  EXPECT_EQ(board->counters().replayed, 1u);
  controller_faults_->send_raw(controller_faults_->recorded().back());
  EXPECT_FALSE(endpoint->poll(cmd_, Clock::now() + 200ms));
  EXPECT_EQ(endpoint->counters().replayed, 1u);
}

TEST_F(HardwareLinkUdp, AReplayedHelloDoesNotResetTheSession) {
  auto endpoint = make_endpoint(key_);
  auto board = make_controller(key_);
  controller_faults_->record(true);
  connect(*board, *endpoint);
  const auto hello = controller_faults_->recorded().back();  // the Hello that was answered
  const auto session = endpoint->session_id();
  const auto replayed_before = endpoint->counters().replayed;
  controller_faults_->send_raw(hello);
  EXPECT_FALSE(endpoint->poll(cmd_, Clock::now() + 200ms));
  EXPECT_EQ(endpoint->counters().replayed, replayed_before + 1);
  EXPECT_EQ(endpoint->session_id(), session);
  board->send_outputs(duties(3), false);
  ASSERT_TRUE(next_command(*endpoint, cmd_));
  EXPECT_EQ(cmd_.duties, duties(3));
}

TEST_F(HardwareLinkUdp, ScansCapturedBeforeABoardRestartAreStale) {
  auto board = make_controller(key_);
  std::vector<std::vector<std::uint8_t>> captured;
  std::uint64_t old_session = 0;
  {
    auto endpoint = make_endpoint(key_);
    board_faults_->record(true);
    connect(*board, *endpoint);
    old_session = board->session_id();
    endpoint->send_inputs(counts(20), 0);
    endpoint->send_inputs(counts(21), 0);
    std::this_thread::sleep_for(20ms);
    ASSERT_TRUE(board->wait_inputs(in_, scan_, Clock::now() + 1s));
    for (const auto& f : board_faults_->recorded())
      if (f[wire::kOffsetType] == static_cast<std::uint8_t>(FrameType::Sensor)) captured.push_back(f);
  }
  ASSERT_EQ(captured.size(), 2u);
  auto endpoint = make_endpoint(key_);  // the board restarted, on the same port
  connect(*board, *endpoint);
  EXPECT_NE(board->session_id(), old_session);
  const auto stale_before = board->counters().stale_session;
  for (const auto& f : captured) board_faults_->send_raw(f);
  EXPECT_FALSE(board->wait_inputs(in_, scan_, Clock::now() + 200ms));
  EXPECT_EQ(board->counters().stale_session, stale_before + 2);
  endpoint->send_inputs(counts(30), 0);
  ASSERT_TRUE(board->wait_inputs(in_, scan_, Clock::now() + 1s));
  EXPECT_EQ(in_, counts(30));
  EXPECT_EQ(scan_.sequence, 1u);
}

TEST_F(HardwareLinkUdp, CommandsCapturedBeforeAControllerRestartAreStale) {
  auto endpoint = make_endpoint(key_);
  std::vector<std::vector<std::uint8_t>> captured;
  {
    auto board = make_controller(key_);
    connect(*board, *endpoint);
    controller_faults_->record(true);
    board->send_outputs(duties(40), false);
    board->send_outputs(duties(41), true);
    ASSERT_TRUE(next_command(*endpoint, cmd_));
    captured = controller_faults_->recorded();
  }
  ASSERT_EQ(captured.size(), 2u);
  auto board = make_controller(key_);  // the controller restarted, on the same port
  connect(*board, *endpoint);
  const auto stale_before = endpoint->counters().stale_session;
  for (const auto& f : captured) controller_faults_->send_raw(f);
  EXPECT_FALSE(endpoint->poll(cmd_, Clock::now() + 200ms));
  EXPECT_EQ(endpoint->counters().stale_session, stale_before + 2);
  board->send_outputs(duties(50), false);
  ASSERT_TRUE(next_command(*endpoint, cmd_));
  EXPECT_EQ(cmd_.duties, duties(50));
  EXPECT_EQ(cmd_.sequence, 1u);
}

TEST_F(HardwareLinkUdp, ReorderedFramesKeepTheNewestAndCountTheOlderReplayed) {
  auto endpoint = make_endpoint(key_);
  auto board = make_controller(key_);
  connect(*board, *endpoint);
  board_faults_->hold_next_for_reorder();
  endpoint->send_inputs(counts(60), 0);  // sequence 1, held
  endpoint->send_inputs(counts(61), 0);  // sequence 2, goes first, then 1
  std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(board->wait_inputs(in_, scan_, Clock::now() + 1s));
  EXPECT_EQ(in_, counts(61));
  EXPECT_EQ(scan_.sequence, 2u);
  EXPECT_FALSE(board->wait_inputs(in_, scan_, Clock::now() + 100ms));
  EXPECT_EQ(board->counters().replayed, 1u);

  controller_faults_->hold_next_for_reorder();
  board->send_outputs(duties(1), false);
  board->send_outputs(duties(2), false);
  std::this_thread::sleep_for(20ms);
  ASSERT_TRUE(next_command(*endpoint, cmd_));
  EXPECT_EQ(cmd_.duties, duties(2));
  EXPECT_FALSE(endpoint->poll(cmd_, Clock::now() + 100ms));
  EXPECT_EQ(endpoint->counters().replayed, 1u);
  EXPECT_TRUE(every_frame_counted_once(board->counters()));
  EXPECT_TRUE(every_frame_counted_once(endpoint->counters()));
}

TEST_F(HardwareLinkUdp, LostCorruptedAndLateFramesAreSeenAsSuch) {
  auto endpoint = make_endpoint(key_);
  auto board = make_controller(key_);
  connect(*board, *endpoint);
  board_faults_->drop_next(1);
  endpoint->send_inputs(counts(70), 0);
  EXPECT_FALSE(board->wait_inputs(in_, scan_, Clock::now() + 100ms));
  board_faults_->corrupt_next(1);
  endpoint->send_inputs(counts(71), 0);
  EXPECT_FALSE(board->wait_inputs(in_, scan_, Clock::now() + 100ms));
  EXPECT_EQ(board->counters().bad_crc, 1u);
  board_faults_->delay(80ms);
  endpoint->send_inputs(counts(72), 0);
  EXPECT_FALSE(board->wait_inputs(in_, scan_, Clock::now() + 20ms));
  endpoint->poll(cmd_, Clock::now() + 100ms);  // the board's loop runs on: the late frame leaves
  ASSERT_TRUE(board->wait_inputs(in_, scan_, Clock::now() + 1s));
  EXPECT_EQ(in_, counts(72));
  EXPECT_EQ(scan_.sequence, 3u);  // 1 was lost, 2 corrupted
  EXPECT_TRUE(every_frame_counted_once(board->counters()));
}

TEST_F(HardwareLinkUdp, ABoardWithOtherChannelsIsRefusedAtOpen) {
  auto endpoint = make_endpoint(key_, kOutputs + 2);
  auto board = make_controller(key_);
  try {
    connect(*board, *endpoint);
    FAIL() << "open() took a board with other channels";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("has 8 outputs, 5 inputs and 12-bit inputs"), std::string::npos) << what;
    EXPECT_NE(what.find("6 outputs, 5 inputs and 12-bit inputs were expected"), std::string::npos) << what;
  }
}

TEST_F(HardwareLinkUdp, NoBoardIsARunErrorWithinTheTimeout) {
  auto board = make_udp_board(controller_side(), key_, kOutputs, kInputs, kBits);
  const auto start = Clock::now();
  try {
    board->open(300ms);
    FAIL() << "open() without a board returned";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no answer from the board at udp 127.0.0.1:" + std::to_string(board_port_) + " within 300 ms"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("same on both sides"), std::string::npos) << what;
  }
  const auto took = Clock::now() - start;
  EXPECT_GE(took, 300ms);
  EXPECT_LT(took, 1000ms);
  EXPECT_GE(board->counters().sent, 3u);  // a Hello every 100 ms
}

TEST_F(HardwareLinkUdp, BadAddressesAndBusyPortsAreRefused) {
  const auto refused = [](UdpConfig c) {
    try {
      UdpChannel channel(c);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused({"0.0.0.0", 0, "board.local", 47000}).find("'board.local' is not an IPv4 address"), std::string::npos);
  EXPECT_NE(refused({"0.0.0.0", 0, "127.0.0.1", 0}).find("peer port 0 is out of range"), std::string::npos);
  EXPECT_NE(refused({"0.0.0.0", 70000, "127.0.0.1", 47000}).find("local port 70000"), std::string::npos);
  EXPECT_NE(refused({"300.1.2.3", 0, "127.0.0.1", 47000}).find("'300.1.2.3'"), std::string::npos);
  EXPECT_THROW(make_udp_board(controller_side(), key_, 0, kInputs, kBits), InputError);
  UdpChannel taken(board_side());
  try {
    UdpChannel again(board_side());
    FAIL() << "bound a port twice";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("Address already in use"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace blaberus::hardware
