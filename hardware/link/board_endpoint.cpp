#include "link/board_endpoint.h"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <stdexcept>

#include "common/errors.h"
#include "link/sodium_init.h"

namespace blaberus::hardware {

BoardEndpoint::BoardEndpoint(std::unique_ptr<ByteChannel> channel, const LinkKey& key, int outputs, int inputs,
                             int input_bits)
    : channel_(std::move(channel)),
      key_(key),
      outputs_(outputs),
      inputs_(inputs),
      input_bits_(input_bits),
      sender_(*channel_, key_),
      rx_(wire::kMaxFrameBytes + 1) {
  const int most = static_cast<int>(wire::kMaxValues);
  if (outputs < 1 || outputs > most || inputs < 1 || inputs > most || input_bits < 1 || input_bits > 16)
    throw InputError(fmt::format("a board has 1..{} outputs and inputs of 1..16 bits, not {} outputs, {} inputs of {} bits",
                                 most, outputs, inputs, input_bits));
  require_sodium();
  newest_.duties.resize(static_cast<std::size_t>(outputs));
}

void BoardEndpoint::take_hello(const Frame& f) {
  const Nonce client = nonce_from_values(std::span<const std::uint16_t>(f.values).first<wire::kNonceValues>());
  if (!seen_hellos_.remember(client)) {
    // A Hello answered before: a replay must not reset the running session.
    ++counters_.replayed;
    return;
  }
  ++counters_.accepted;
  const Nonce board = random_nonce();
  std::array<std::uint16_t, wire::kWelcomeValues> welcome{};
  nonce_to_values(client, std::span<std::uint16_t>(welcome).first<wire::kNonceValues>());
  nonce_to_values(board, std::span<std::uint16_t>(welcome).subspan<wire::kNonceValues, wire::kNonceValues>());
  welcome[2 * wire::kNonceValues] = static_cast<std::uint16_t>(outputs_);
  welcome[2 * wire::kNonceValues + 1] = static_cast<std::uint16_t>(inputs_);
  welcome[2 * wire::kNonceValues + 2] = static_cast<std::uint16_t>(input_bits_);
  const std::uint64_t id = derive_session_id(key_, client, board);
  // The new session replaces the old one; a command of the old one not yet taken is dropped.
  sender_.start(id);
  guard_.start(id);
  has_new_ = false;
  sender_.send_handshake(FrameType::Welcome, welcome);
}

void BoardEndpoint::take(std::span<const std::uint8_t> bytes) {
  if (!decode_counted(bytes, key_, frame_, counters_)) return;
  const Frame& f = frame_;
  switch (f.type) {
    case FrameType::Hello:
      if (f.session != 0 || f.values.size() != wire::kHelloValues) break;
      take_hello(f);
      return;
    case FrameType::Command:
      if (f.values.size() != static_cast<std::size_t>(outputs_)) break;
      if (!admit_counted(guard_, f, counters_)) return;
      ++counters_.accepted;
      if (has_new_) ++counters_.superseded;
      std::copy(f.values.begin(), f.values.end(), newest_.duties.begin());
      newest_.estop = (f.flags & wire::kCommandEstop) != 0;
      newest_.sequence = f.sequence;
      has_new_ = true;
      return;
    case FrameType::Heartbeat:
      if (!f.values.empty()) break;
      if (!admit_counted(guard_, f, counters_)) return;
      ++counters_.accepted;
      ++counters_.heartbeats;
      return;
    case FrameType::Welcome:
    case FrameType::Sensor:
      // Frames for the controller: authentic, but never taken here (one of ours reflected back).
      break;
  }
  ++counters_.malformed;
}

bool BoardEndpoint::poll(Command& out, Clock::time_point deadline) {
  while (!has_new_) {
    const int n = channel_->receive(rx_, deadline);
    if (n <= 0) break;
    take(std::span<const std::uint8_t>(rx_).first(static_cast<std::size_t>(n)));
  }
  // Whatever else is there already: the newest command wins.
  for (;;) {
    const int n = channel_->receive(rx_, Clock::time_point{});
    if (n <= 0) break;
    take(std::span<const std::uint8_t>(rx_).first(static_cast<std::size_t>(n)));
  }
  if (!has_new_) return false;
  out.duties.assign(newest_.duties.begin(), newest_.duties.end());
  out.estop = newest_.estop;
  out.sequence = newest_.sequence;
  has_new_ = false;
  return true;
}

void BoardEndpoint::send_inputs(std::span<const std::uint16_t> counts, std::uint16_t status) {
  if (counts.size() != static_cast<std::size_t>(inputs_))
    throw std::invalid_argument(fmt::format("board endpoint: {} counts given, the board has {} inputs", counts.size(), inputs_));
  if (!sender_.active()) return;
  sender_.send(FrameType::Sensor, status, counts);
}

void BoardEndpoint::send_heartbeat() {
  if (sender_.active()) sender_.send(FrameType::Heartbeat, 0, {});
}

LinkCounters BoardEndpoint::counters() const {
  LinkCounters c = counters_;
  c.sent = sender_.sent();
  c.wrong_peer = channel_->wrong_peer();
  return c;
}

}  // namespace blaberus::hardware
