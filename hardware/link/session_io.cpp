#include "link/session_io.h"

#include <limits>
#include <stdexcept>

#include "common/errors.h"

namespace blaberus::hardware {

bool decode_counted(std::span<const std::uint8_t> bytes, const LinkKey& key, Frame& out, LinkCounters& counters) {
  ++counters.received;
  switch (decode_frame(bytes, key, out)) {
    case DecodeResult::Ok: return true;
    case DecodeResult::Malformed: ++counters.malformed; return false;
    case DecodeResult::BadVersion: ++counters.bad_version; return false;
    case DecodeResult::BadCrc: ++counters.bad_crc; return false;
    case DecodeResult::BadMac: ++counters.bad_mac; return false;
  }
  ++counters.malformed;
  return false;
}

bool admit_counted(SequenceGuard& guard, const Frame& frame, LinkCounters& counters) {
  switch (guard.admit(frame.session, frame.sequence)) {
    case SequenceGuard::Verdict::Accept: return true;
    case SequenceGuard::Verdict::StaleSession: ++counters.stale_session; return false;
    case SequenceGuard::Verdict::Replayed: ++counters.replayed; return false;
  }
  return false;
}

FrameSender::FrameSender(ByteChannel& channel, const LinkKey& key)
    : channel_(channel), key_(key), buffer_(wire::kMaxFrameBytes) {}

void FrameSender::send(FrameType type, std::uint16_t flags, std::span<const std::uint16_t> values) {
  if (session_ == 0) throw std::logic_error("link: a session frame sent before the session started");
  if (sequence_ == std::numeric_limits<std::uint32_t>::max())
    throw RunError(channel_.describe() + ": the session's sequence numbers are used up; open the link again");
  emit(type, session_, ++sequence_, flags, values);
}

void FrameSender::send_handshake(FrameType type, std::span<const std::uint16_t> values) {
  emit(type, 0, 0, 0, values);
}

void FrameSender::emit(FrameType type, std::uint64_t session, std::uint32_t sequence, std::uint16_t flags,
                       std::span<const std::uint16_t> values) {
  const std::size_t n = encode_frame(buffer_, type, session, sequence, flags, values, key_);
  channel_.send(std::span<const std::uint8_t>(buffer_).first(n));
  ++sent_;
}

}  // namespace blaberus::hardware
