// The framed link over a serial line, a pseudo-terminal pair standing in for the cable: the
// board endpoint on the master side, the controller opening the slave device. Frames pass;
// garbage and corrupted frames in the stream are skipped and what follows still arrives.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <thread>
#include <vector>

#include "common/errors.h"
#include "hardware_link_support.h"
#include "link/board_factory.h"
#include "link/faulty_channel.h"
#include "link/pty_pair.h"
#include "link/serial_channel.h"
#include "link/serial_framer.h"
#include "link/serial_rate.h"

namespace blaberus::hardware {
namespace {

using namespace hardware::testing;

constexpr int kOutputs = 96;
constexpr int kInputs = 96;
constexpr int kBits = 12;

std::vector<std::uint8_t> frame_of(std::uint32_t seq, const std::vector<std::uint16_t>& values, const LinkKey& key) {
  std::vector<std::uint8_t> out(wire::kMaxFrameBytes);
  out.resize(encode_frame(out, FrameType::Sensor, 9, seq, 0, values, key));
  return out;
}

// A fixed key: the framer tests then see the same bytes (MACs included) on every run.
LinkKey fixed_key() {
  std::array<std::uint8_t, LinkKey::kBytes> b{};
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(3 * i + 1);
  return LinkKey::from_bytes(b);
}

void feed(SerialFramer& f, const std::vector<std::uint8_t>& bytes) {
  auto area = f.write_area();
  ASSERT_GE(area.size(), bytes.size());
  std::copy(bytes.begin(), bytes.end(), area.begin());
  f.commit(bytes.size());
}

TEST(HardwareLinkSerialFramer, FindsFramesBetweenGarbageAndAcrossReads) {
  const LinkKey key = fixed_key();
  const auto a = frame_of(1, {1, 2, 3}, key), b = frame_of(2, {4, 5}, key);
  SerialFramer f;
  feed(f, {0x00, 0x52, 0x13, 0x56, 0x52});  // noise, and an 'R' that is not followed by 'V'
  EXPECT_TRUE(f.next().empty());
  std::vector<std::uint8_t> rest = a;
  rest.insert(rest.end(), {0xFF, 0x52});  // garbage, then a lone 'R' at the end
  feed(f, std::vector<std::uint8_t>(rest.begin(), rest.begin() + 10));
  EXPECT_TRUE(f.next().empty());  // a header not yet whole
  feed(f, std::vector<std::uint8_t>(rest.begin() + 10, rest.end()));
  const auto got_a = f.next();
  EXPECT_EQ(std::vector<std::uint8_t>(got_a.begin(), got_a.end()), a);
  EXPECT_TRUE(f.next().empty());
  EXPECT_EQ(f.buffered(), 1u);  // the 'R' is kept: it may start the next frame
  feed(f, std::vector<std::uint8_t>(b.begin() + 1, b.end()));
  const auto got_b = f.next();
  EXPECT_EQ(std::vector<std::uint8_t>(got_b.begin(), got_b.end()), b);
}

TEST(HardwareLinkSerialFramer, ACorruptedCandidateIsHandedOutAndTheSearchResumesInsideIt) {
  const LinkKey key = fixed_key();
  const auto good = frame_of(2, {7, 8, 9}, key);
  // A corrupted frame whose count claims more than it has swallows the next frame's bytes: the
  // search resumes one byte after its magic, so the hidden frame is still found.
  auto bad = frame_of(1, {1, 2, 3}, key);
  bad[wire::kOffsetCount] = 20;
  std::vector<std::uint8_t> stream = bad;
  stream.insert(stream.end(), good.begin(), good.end());
  stream.resize(stream.size() + 40, 0x00);  // enough for the lie to be whole
  SerialFramer f;
  feed(f, stream);
  const auto first = f.next();
  EXPECT_EQ(first.size(), wire::frame_bytes(20));
  Frame out;
  EXPECT_EQ(decode_frame(first, key, out), DecodeResult::BadCrc);
  const auto second = f.next();
  EXPECT_EQ(std::vector<std::uint8_t>(second.begin(), second.end()), good);
}

TEST(HardwareLinkSerialFramer, AMagicWithAnImpossibleCountIsAMalformedHeader) {
  const LinkKey key = fixed_key();
  auto f0 = frame_of(1, {1}, key);
  f0[wire::kOffsetCount + 1] = 0xFF;  // count > kMaxValues
  SerialFramer f;
  feed(f, f0);
  const auto c = f.next();
  EXPECT_EQ(c.size(), wire::kHeaderBytes);
  Frame out;
  EXPECT_EQ(decode_frame(c, key, out), DecodeResult::Malformed);
}

class HardwareLinkSerial : public ::testing::Test {
 protected:
  void SetUp() override {
    auto faulty = std::make_unique<FaultyChannel>(std::make_unique<SerialChannel>(pty_.master_fd(), "pty master"));
    board_faults_ = faulty.get();
    endpoint_ = std::make_unique<BoardEndpoint>(std::move(faulty), key_, kOutputs, kInputs, kBits);
    board_ = std::make_unique<FramedBoard>(std::make_unique<SerialChannel>(SerialConfig{pty_.slave_path(), 3'000'000}), key_,
                                           kOutputs, kInputs, kBits);
    connect(*board_, *endpoint_);
  }

  static std::vector<std::uint16_t> values(std::uint16_t base) {
    std::vector<std::uint16_t> v(96);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint16_t>(base * 100 + i);
    return v;
  }

  LinkKey key_ = LinkKey::generate();
  PtyPair pty_;
  FaultyChannel* board_faults_ = nullptr;
  std::unique_ptr<BoardEndpoint> endpoint_;
  std::unique_ptr<FramedBoard> board_;
  std::vector<std::uint16_t> in_ = std::vector<std::uint16_t>(kInputs);
  InputScan scan_;
  BoardEndpoint::Command cmd_;
};

TEST_F(HardwareLinkSerial, CommandsAndScansPassOverThePty) {
  EXPECT_EQ(board_->describe(), "serial " + pty_.slave_path());
  EXPECT_EQ(board_->session_id(), endpoint_->session_id());
  for (std::uint16_t i = 1; i <= 5; ++i) {
    board_->send_outputs(values(i), i == 5);
    ASSERT_TRUE(next_command(*endpoint_, cmd_));
    EXPECT_EQ(cmd_.duties, values(i));
    EXPECT_EQ(cmd_.estop, i == 5);
    endpoint_->send_inputs(values(static_cast<std::uint16_t>(i + 100)), wire::kStatusSafeState);
    ASSERT_TRUE(board_->wait_inputs(in_, scan_, Clock::now() + 1s));
    EXPECT_EQ(in_, values(static_cast<std::uint16_t>(i + 100)));
    EXPECT_EQ(scan_.status, wire::kStatusSafeState);
  }
  EXPECT_EQ(endpoint_->counters().dropped(), 0u);
  EXPECT_EQ(board_->counters().malformed + board_->counters().bad_crc, 0u);
}

TEST_F(HardwareLinkSerial, GarbageAndACorruptedFrameAreSkippedAndTheNextFrameArrives) {
  const std::vector<std::uint8_t> garbage = {0x00, 0x52, 0x01, 0x56, 0x52, 0x52, 0xAA, 0x0D, 0x0A, 0x52};
  board_faults_->send_raw(garbage);
  endpoint_->send_inputs(values(1), 0);
  board_faults_->send_raw(garbage);
  ASSERT_TRUE(board_->wait_inputs(in_, scan_, Clock::now() + 1s));
  EXPECT_EQ(in_, values(1));
  EXPECT_EQ(scan_.sequence, 1u);

  board_faults_->corrupt_next(1);
  endpoint_->send_inputs(values(2), 0);  // sequence 2, its CRC fails
  endpoint_->send_inputs(values(3), 0);  // sequence 3
  ASSERT_TRUE(board_->wait_inputs(in_, scan_, Clock::now() + 1s));
  EXPECT_EQ(in_, values(3));
  EXPECT_EQ(scan_.sequence, 3u);
  EXPECT_GE(board_->counters().bad_crc, 1u);
  EXPECT_EQ(board_->counters().bad_mac, 0u);
  EXPECT_TRUE(every_frame_counted_once(board_->counters()));
}

TEST_F(HardwareLinkSerial, TheSerialFactoryOpensThePtyToo) {
  auto board = make_serial_board({pty_.slave_path(), 115200}, key_, kOutputs, kInputs, kBits);
  EXPECT_EQ(board->describe(), "serial " + pty_.slave_path());
}

TEST(HardwareLinkSerialDevice, AMissingDeviceIsARunErrorNamingIt) {
  try {
    SerialChannel channel(SerialConfig{"/dev/ttyBLABERUS_NONE", 115200});
    FAIL() << "opened a device that is not there";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot open serial device /dev/ttyBLABERUS_NONE"), std::string::npos) << what;
  }
  EXPECT_THROW((SerialChannel(SerialConfig{"/dev/ttyS0", 0})), InputError);
}

TEST(HardwareLinkSerialDevice, TheLineRateIsTheLargerFrameAtTenBitsAByte) {
  // 96 + 96 channels at 1 kHz: a frame is 24 + 2 * 96 + 4 + 32 = 252 bytes, 2520 bits on the
  // line (8N1), a thousand a second.
  EXPECT_EQ(serial_bits_per_second_needed(96, 96, 1000), 2'520'000);
  EXPECT_EQ(serial_bits_per_second_needed(96, 16, 500), 252 * 10 * 500);  // the larger direction sets it
  EXPECT_EQ(serial_bits_per_second_needed(16, 96, 500), 252 * 10 * 500);
  static_assert(serial_bits_per_second_needed(8, 8, 100) == (24 + 16 + 36) * 10 * 100);
}

}  // namespace
}  // namespace blaberus::hardware
