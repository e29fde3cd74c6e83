#pragma once
// The controller's end of a framed link (udp, serial): a Board over any ByteChannel that agrees a
// session with the board (PROTOCOL.md, "session"), sends commands and takes the newest valid
// sensor scan, counting everything it refuses. Nothing on the per-cycle path allocates.
#include <memory>
#include <vector>

#include "link/board.h"
#include "link/byte_channel.h"
#include "link/frame.h"
#include "link/link_key.h"
#include "link/session.h"
#include "link/session_io.h"

namespace blaberus::hardware {

class FramedBoard final : public Board {
 public:
  // outputs and inputs: 1..wire::kMaxValues, input_bits: 1..16 (InputError otherwise).
  FramedBoard(std::unique_ptr<ByteChannel> channel, const LinkKey& key, int outputs, int inputs, int input_bits);

  // Sends Hello (a fresh nonce every 100 ms) until a Welcome answers the latest one or the
  // timeout passes. May be called again to start a new session (after the board restarted).
  void open(std::chrono::milliseconds timeout) override;
  void send_outputs(std::span<const std::uint16_t> duties, bool estop) override;
  bool poll_inputs(std::span<std::uint16_t> counts, InputScan& scan) override;
  bool wait_inputs(std::span<std::uint16_t> counts, InputScan& scan, std::chrono::steady_clock::time_point deadline) override;
  void send_heartbeat() override;

  int outputs() const override { return outputs_; }
  int inputs() const override { return inputs_; }
  int input_bits() const override { return input_bits_; }
  LinkCounters counters() const override;
  std::string describe() const override { return channel_->describe(); }

  std::uint64_t session_id() const { return sender_.session(); }  // 0 before open
  ByteChannel& channel() { return *channel_; }

  static constexpr std::chrono::milliseconds kHelloRetry{100};

 private:
  void take(std::span<const std::uint8_t> bytes);  // one arrived frame: counted, and applied if valid
  void take_welcome(const Frame& f);
  void drain();                                     // takes everything there now
  bool deliver(std::span<std::uint16_t> counts, InputScan& scan);
  void check_counts(std::span<std::uint16_t> counts) const;

  std::unique_ptr<ByteChannel> channel_;
  LinkKey key_;
  int outputs_, inputs_, input_bits_;
  FrameSender sender_;
  SequenceGuard guard_;           // the board -> controller direction
  bool awaiting_welcome_ = false;
  Nonce hello_nonce_{};           // of the latest Hello sent
  LinkCounters counters_;
  std::vector<std::uint8_t> rx_;  // one received frame (kMaxFrameBytes + 1)
  Frame frame_;
  std::vector<std::uint16_t> newest_;  // counts of the newest valid scan not yet delivered
  InputScan newest_scan_;
  bool has_new_ = false;
};

}  // namespace blaberus::hardware
