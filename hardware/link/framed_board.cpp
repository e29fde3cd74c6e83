#include "link/framed_board.h"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <stdexcept>

#include "common/errors.h"
#include "link/board_factory.h"
#include "link/serial_channel.h"
#include "link/sodium_init.h"
#include "link/udp_channel.h"

namespace blaberus::hardware {

namespace {

void check_channel_counts(int outputs, int inputs, int input_bits) {
  const int most = static_cast<int>(wire::kMaxValues);
  if (outputs < 1 || outputs > most || inputs < 1 || inputs > most)
    throw InputError(fmt::format("a framed board has 1..{} outputs and 1..{} inputs, not {} and {}", most, most, outputs, inputs));
  if (input_bits < 1 || input_bits > 16)
    throw InputError(fmt::format("input_bits {} is not an ADC resolution (1..16 bits)", input_bits));
}

std::string channels_text(int outputs, int inputs, int bits) {
  return fmt::format("{} outputs, {} inputs and {}-bit inputs", outputs, inputs, bits);
}

}  // namespace

FramedBoard::FramedBoard(std::unique_ptr<ByteChannel> channel, const LinkKey& key, int outputs, int inputs, int input_bits)
    : channel_(std::move(channel)),
      key_(key),
      outputs_(outputs),
      inputs_(inputs),
      input_bits_(input_bits),
      sender_(*channel_, key_),
      rx_(wire::kMaxFrameBytes + 1) {
  check_channel_counts(outputs, inputs, input_bits);
  require_sodium();
  newest_.resize(static_cast<std::size_t>(inputs));  // after the check: never sized by a wrong count
}

void FramedBoard::open(std::chrono::milliseconds timeout) {
  using Clock = ByteChannel::Clock;
  sender_.stop();
  guard_.stop();
  has_new_ = false;
  const std::uint64_t bad_mac_before = counters_.bad_mac;
  const auto deadline = Clock::now() + timeout;
  awaiting_welcome_ = true;
  do {
    // A fresh nonce per Hello: the board answers a nonce only once.
    hello_nonce_ = random_nonce();
    std::array<std::uint16_t, wire::kHelloValues> hello{};
    nonce_to_values(hello_nonce_, hello);
    sender_.send_handshake(FrameType::Hello, hello);
    const auto retry_at = std::min(deadline, Clock::now() + kHelloRetry);
    while (awaiting_welcome_) {
      const int n = channel_->receive(rx_, retry_at);
      if (n <= 0) break;
      take(std::span<const std::uint8_t>(rx_).first(static_cast<std::size_t>(n)));
    }
  } while (awaiting_welcome_ && Clock::now() < deadline);
  if (!awaiting_welcome_) return;
  awaiting_welcome_ = false;
  std::string why = "is blaberus-board running and is the key the same on both sides?";
  if (counters_.bad_mac > bad_mac_before)
    why = fmt::format("{} frame(s) arrived whose MAC does not verify: the two sides hold different keys",
                      counters_.bad_mac - bad_mac_before);
  throw RunError(fmt::format("no answer from the board at {} within {} ms; {}", describe(), timeout.count(), why));
}

void FramedBoard::take_welcome(const Frame& f) {
  const auto echoed = nonce_from_values(std::span<const std::uint16_t>(f.values).first<wire::kNonceValues>());
  if (!awaiting_welcome_ || echoed != hello_nonce_) {
    // An answer to an earlier Hello (ours, retried, or of a run before this one).
    ++counters_.stale_session;
    return;
  }
  const auto board_nonce =
      nonce_from_values(std::span<const std::uint16_t>(f.values).subspan<wire::kNonceValues, wire::kNonceValues>());
  const int outputs = f.values[2 * wire::kNonceValues];
  const int inputs = f.values[2 * wire::kNonceValues + 1];
  const int bits = f.values[2 * wire::kNonceValues + 2];
  ++counters_.accepted;
  awaiting_welcome_ = false;
  if (outputs != outputs_ || inputs != inputs_ || bits != input_bits_)
    throw RunError(fmt::format("the board at {} has {}, but {} were expected (check the board's configuration and the channel map)",
                               describe(), channels_text(outputs, inputs, bits), channels_text(outputs_, inputs_, input_bits_)));
  const std::uint64_t id = derive_session_id(key_, hello_nonce_, board_nonce);
  sender_.start(id);
  guard_.start(id);
}

void FramedBoard::take(std::span<const std::uint8_t> bytes) {
  if (!decode_counted(bytes, key_, frame_, counters_)) return;
  const Frame& f = frame_;
  switch (f.type) {
    case FrameType::Welcome:
      if (f.session != 0 || f.values.size() != wire::kWelcomeValues) break;
      take_welcome(f);
      return;
    case FrameType::Sensor:
      if (f.values.size() != static_cast<std::size_t>(inputs_)) break;
      if (!admit_counted(guard_, f, counters_)) return;
      ++counters_.accepted;
      if (has_new_) ++counters_.superseded;
      std::copy(f.values.begin(), f.values.end(), newest_.begin());
      newest_scan_ = InputScan{f.sequence, f.flags};
      has_new_ = true;
      return;
    case FrameType::Heartbeat:
      if (!f.values.empty()) break;
      if (!admit_counted(guard_, f, counters_)) return;
      ++counters_.accepted;
      ++counters_.heartbeats;
      return;
    case FrameType::Hello:
    case FrameType::Command:
      // Frames for the board: authentic, but never taken here (one of ours reflected back).
      break;
  }
  ++counters_.malformed;
}

void FramedBoard::drain() {
  for (;;) {
    // A deadline already past: take what is there, do not wait.
    const int n = channel_->receive(rx_, ByteChannel::Clock::time_point{});
    if (n <= 0) return;
    take(std::span<const std::uint8_t>(rx_).first(static_cast<std::size_t>(n)));
  }
}

bool FramedBoard::deliver(std::span<std::uint16_t> counts, InputScan& scan) {
  if (!has_new_) return false;
  std::copy(newest_.begin(), newest_.end(), counts.begin());
  scan = newest_scan_;
  has_new_ = false;
  return true;
}

void FramedBoard::check_counts(std::span<std::uint16_t> counts) const {
  if (counts.size() != static_cast<std::size_t>(inputs_))
    throw std::invalid_argument(fmt::format("{}: {} counts asked for, the board has {} inputs", describe(), counts.size(), inputs_));
}

void FramedBoard::send_outputs(std::span<const std::uint16_t> duties, bool estop) {
  if (duties.size() != static_cast<std::size_t>(outputs_))
    throw std::invalid_argument(fmt::format("{}: {} duties given, the board has {} outputs", describe(), duties.size(), outputs_));
  sender_.send(FrameType::Command, estop ? wire::kCommandEstop : 0, duties);
}

void FramedBoard::send_heartbeat() { sender_.send(FrameType::Heartbeat, 0, {}); }

bool FramedBoard::poll_inputs(std::span<std::uint16_t> counts, InputScan& scan) {
  check_counts(counts);
  drain();
  return deliver(counts, scan);
}

bool FramedBoard::wait_inputs(std::span<std::uint16_t> counts, InputScan& scan, std::chrono::steady_clock::time_point deadline) {
  check_counts(counts);
  drain();
  while (!has_new_) {
    const int n = channel_->receive(rx_, deadline);
    if (n <= 0) break;
    take(std::span<const std::uint8_t>(rx_).first(static_cast<std::size_t>(n)));
  }
  drain();  // whatever came with it: the newest scan wins
  return deliver(counts, scan);
}

LinkCounters FramedBoard::counters() const {
  LinkCounters c = counters_;
  c.sent = sender_.sent();
  c.wrong_peer = channel_->wrong_peer();
  return c;
}

std::unique_ptr<Board> make_udp_board(const UdpConfig& config, const LinkKey& key, int outputs, int inputs, int input_bits) {
  check_channel_counts(outputs, inputs, input_bits);
  return std::make_unique<FramedBoard>(std::make_unique<UdpChannel>(config), key, outputs, inputs, input_bits);
}

std::unique_ptr<Board> make_serial_board(const SerialConfig& config, const LinkKey& key, int outputs, int inputs,
                                         int input_bits) {
  check_channel_counts(outputs, inputs, input_bits);
  return std::make_unique<FramedBoard>(std::make_unique<SerialChannel>(config), key, outputs, inputs, input_bits);
}

}  // namespace blaberus::hardware
