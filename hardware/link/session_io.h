#pragma once
// The plumbing both ends of a session share (FramedBoard, the controller's; BoardEndpoint, the
// board's): counting every arrived frame under LinkCounters, and sending frames with the
// session's next sequence number from a preallocated buffer.
#include <cstdint>
#include <span>
#include <vector>

#include "link/board.h"
#include "link/byte_channel.h"
#include "link/frame.h"
#include "link/session.h"

namespace blaberus::hardware {

// Decodes one arrived frame into `out`, counting it as received and, when refused, under the
// reason. True when it decoded.
bool decode_counted(std::span<const std::uint8_t> bytes, const LinkKey& key, Frame& out, LinkCounters& counters);

// Judges a decoded frame against the session (guard), counting stale and replayed ones. True
// when it may be accepted (its sequence is then the last one).
bool admit_counted(SequenceGuard& guard, const Frame& frame, LinkCounters& counters);

class FrameSender {
 public:
  FrameSender(ByteChannel& channel, const LinkKey& key);

  void start(std::uint64_t session) {
    session_ = session;
    sequence_ = 0;
  }
  void stop() { session_ = 0; }
  bool active() const { return session_ != 0; }
  std::uint64_t session() const { return session_; }

  // A frame of the session with its next sequence number. Throws RunError when the session's
  // 2^32 - 1 numbers are used up (49 days at 1 kHz): the controller must open a new one.
  void send(FrameType type, std::uint16_t flags, std::span<const std::uint16_t> values);
  // Hello and Welcome: session 0, sequence 0 (their nonces make them fresh).
  void send_handshake(FrameType type, std::span<const std::uint16_t> values);

  std::uint64_t sent() const { return sent_; }

 private:
  void emit(FrameType type, std::uint64_t session, std::uint32_t sequence, std::uint16_t flags,
            std::span<const std::uint16_t> values);

  ByteChannel& channel_;
  const LinkKey& key_;
  std::vector<std::uint8_t> buffer_;
  std::uint64_t session_ = 0;
  std::uint32_t sequence_ = 0;
  std::uint64_t sent_ = 0;
};

}  // namespace blaberus::hardware
