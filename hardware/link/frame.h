#pragma once
// The frame codec of protocol version 1 (hardware/PROTOCOL.md, "wire format"): a fixed header,
// u16 values, a CRC-32 for line noise and a MAC for authenticity, all little-endian. Encoding
// writes into a caller's buffer and decoding into a caller's Frame, so the control loop
// allocates nothing per frame. What a frame means (sessions, sequence order) is session.h's.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "link/link_key.h"
#include "link/wire.h"

namespace blaberus::hardware {

enum class FrameType : std::uint8_t {
  Hello = 1,      // controller -> board: start a session (client nonce)
  Welcome = 2,    // board -> controller: the session's other nonce and the board's channels
  Command = 3,    // controller -> board: one duty per output channel; flag bit 0 = estop
  Sensor = 4,     // board -> controller: one raw count per input channel; flags = status bits
  Heartbeat = 5,  // either way: alive, nothing to say
};

// Why a frame was refused, in the order the checks run.
enum class DecodeResult {
  Ok,
  Malformed,   // too short or long, bad magic, a count that does not fit, unknown type, reserved != 0
  BadVersion,  // another protocol version
  BadCrc,      // the CRC-32 does not match: corrupted on the way
  BadMac,      // the CRC matches but the MAC does not verify: not made with this key
};
const char* to_string(DecodeResult r);

struct Frame {
  FrameType type = FrameType::Heartbeat;
  std::uint64_t session = 0;
  std::uint32_t sequence = 0;
  std::uint16_t flags = 0;
  std::vector<std::uint16_t> values;  // reserved for wire::kMaxValues: decoding never allocates

  Frame() { values.reserve(wire::kMaxValues); }
};

// Writes one frame into `out` and returns its size (wire::frame_bytes(values.size())).
// Throws std::length_error when `out` is too small or there are more than wire::kMaxValues values.
std::size_t encode_frame(std::span<std::uint8_t> out, FrameType type, std::uint64_t session, std::uint32_t sequence,
                         std::uint16_t flags, std::span<const std::uint16_t> values, const LinkKey& key);

// Checks one whole frame (exactly its bytes) and, when Ok, fills `out`. `out` is left in an
// unspecified state otherwise.
DecodeResult decode_frame(std::span<const std::uint8_t> bytes, const LinkKey& key, Frame& out);

// For finding frames in a byte stream (serial): the whole frame's size from the first
// wire::kHeaderBytes bytes, or 0 when they do not start with the magic or the count is too large.
std::size_t frame_size_from_header(std::span<const std::uint8_t> header);

// True when the CRC-32 of a whole frame's bytes matches (no key needed: the serial resync uses it).
bool frame_crc_ok(std::span<const std::uint8_t> frame);

}  // namespace blaberus::hardware
