#pragma once
// The board's end of a framed link, for the board emulator (and the tests): answers Hellos with
// a Welcome and a fresh session, takes the newest valid command, sends sensor scans and
// heartbeats. What the board does with a command (and its watchdog) is the emulator's.
#include <chrono>
#include <memory>
#include <vector>

#include "link/board.h"
#include "link/byte_channel.h"
#include "link/frame.h"
#include "link/link_key.h"
#include "link/session.h"
#include "link/session_io.h"

namespace blaberus::hardware {

class BoardEndpoint {
 public:
  using Clock = std::chrono::steady_clock;

  struct Command {
    std::vector<std::uint16_t> duties;  // one per output channel, 0..kDutyFull
    bool estop = false;
    std::uint32_t sequence = 0;
  };

  // outputs and inputs: 1..wire::kMaxValues, input_bits: 1..16 (InputError otherwise): what the
  // Welcome reports.
  BoardEndpoint(std::unique_ptr<ByteChannel> channel, const LinkKey& key, int outputs, int inputs, int input_bits);

  // Waits until a new valid command arrives or `deadline` passes, taking (and counting) every
  // frame on the way; a Hello with an unseen nonce starts a new session, replacing the old one.
  // True, with the newest command in `out`, when one newer than the last returned arrived.
  bool poll(Command& out, Clock::time_point deadline);

  bool in_session() const { return sender_.active(); }
  std::uint64_t session_id() const { return sender_.session(); }  // 0 before the first Hello

  // A sensor frame (counts: inputs() raw counts; status: wire::kStatus* bits). Nothing is sent
  // before a session exists: there is nobody to send it to.
  void send_inputs(std::span<const std::uint16_t> counts, std::uint16_t status);
  void send_heartbeat();

  int outputs() const { return outputs_; }
  int inputs() const { return inputs_; }
  int input_bits() const { return input_bits_; }
  LinkCounters counters() const;
  // The channel itself: to send hand-made or replayed bytes, or reach a FaultyChannel's controls.
  ByteChannel& channel() { return *channel_; }

 private:
  void take(std::span<const std::uint8_t> bytes);
  void take_hello(const Frame& f);

  std::unique_ptr<ByteChannel> channel_;
  LinkKey key_;
  int outputs_, inputs_, input_bits_;
  FrameSender sender_;
  SequenceGuard guard_;  // the controller -> board direction
  NonceHistory seen_hellos_;
  LinkCounters counters_;
  std::vector<std::uint8_t> rx_;
  Frame frame_;
  Command newest_;
  bool has_new_ = false;
};

}  // namespace blaberus::hardware
