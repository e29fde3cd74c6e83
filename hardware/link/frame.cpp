#include "link/frame.h"

#include <sodium.h>
#include <zlib.h>

#include <stdexcept>

namespace blaberus::hardware {

static_assert(wire::kMacBytes == crypto_auth_BYTES);

namespace {

void put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void put32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint16_t get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t get32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
std::uint64_t get64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::uint32_t crc_of(const std::uint8_t* p, std::size_t n) {
  return static_cast<std::uint32_t>(::crc32(0L, p, static_cast<uInt>(n)));
}

}  // namespace

const char* to_string(DecodeResult r) {
  switch (r) {
    case DecodeResult::Ok: return "ok";
    case DecodeResult::Malformed: return "malformed";
    case DecodeResult::BadVersion: return "bad version";
    case DecodeResult::BadCrc: return "bad crc";
    case DecodeResult::BadMac: return "bad mac";
  }
  return "?";
}

std::size_t encode_frame(std::span<std::uint8_t> out, FrameType type, std::uint64_t session, std::uint32_t sequence,
                         std::uint16_t flags, std::span<const std::uint16_t> values, const LinkKey& key) {
  if (values.size() > wire::kMaxValues) throw std::length_error("frame: more values than a frame carries");
  const std::size_t total = wire::frame_bytes(values.size());
  if (out.size() < total) throw std::length_error("frame: the output buffer is too small");
  std::uint8_t* p = out.data();
  p[0] = wire::kMagic0;
  p[1] = wire::kMagic1;
  p[wire::kOffsetVersion] = wire::kVersion;
  p[wire::kOffsetType] = static_cast<std::uint8_t>(type);
  put64(p + wire::kOffsetSession, session);
  put32(p + wire::kOffsetSequence, sequence);
  put16(p + wire::kOffsetFlags, flags);
  put16(p + wire::kOffsetCount, static_cast<std::uint16_t>(values.size()));
  put32(p + wire::kOffsetReserved, 0);
  std::uint8_t* v = p + wire::kHeaderBytes;
  for (std::size_t i = 0; i < values.size(); ++i) put16(v + 2 * i, values[i]);
  const std::size_t body = wire::kHeaderBytes + 2 * values.size();
  put32(p + body, crc_of(p, body));
  crypto_auth(p + body + wire::kCrcBytes, p, body + wire::kCrcBytes, key.bytes().data());
  return total;
}

std::size_t frame_size_from_header(std::span<const std::uint8_t> header) {
  if (header.size() < wire::kHeaderBytes || header[0] != wire::kMagic0 || header[1] != wire::kMagic1) return 0;
  const std::size_t count = get16(header.data() + wire::kOffsetCount);
  if (count > wire::kMaxValues) return 0;
  return wire::frame_bytes(count);
}

bool frame_crc_ok(std::span<const std::uint8_t> frame) {
  if (frame.size() < wire::kHeaderBytes + wire::kCrcBytes + wire::kMacBytes) return false;
  const std::size_t body = frame.size() - wire::kCrcBytes - wire::kMacBytes;
  return crc_of(frame.data(), body) == get32(frame.data() + body);
}

DecodeResult decode_frame(std::span<const std::uint8_t> bytes, const LinkKey& key, Frame& out) {
  // Structure first: nothing below may read past what a well-formed frame holds.
  const std::size_t total = frame_size_from_header(bytes);
  if (total == 0 || bytes.size() != total) return DecodeResult::Malformed;
  const std::uint8_t* p = bytes.data();
  if (p[wire::kOffsetVersion] != wire::kVersion) return DecodeResult::BadVersion;
  if (!frame_crc_ok(bytes)) return DecodeResult::BadCrc;
  const std::size_t signed_bytes = total - wire::kMacBytes;
  if (crypto_auth_verify(p + signed_bytes, p, signed_bytes, key.bytes().data()) != 0) return DecodeResult::BadMac;
  // Authentic, but this version does not know what it means.
  const std::uint8_t type = p[wire::kOffsetType];
  if (type < static_cast<std::uint8_t>(FrameType::Hello) || type > static_cast<std::uint8_t>(FrameType::Heartbeat) ||
      get32(p + wire::kOffsetReserved) != 0)
    return DecodeResult::Malformed;
  out.type = static_cast<FrameType>(type);
  out.session = get64(p + wire::kOffsetSession);
  out.sequence = get32(p + wire::kOffsetSequence);
  out.flags = get16(p + wire::kOffsetFlags);
  const std::size_t count = get16(p + wire::kOffsetCount);
  out.values.resize(count);
  for (std::size_t i = 0; i < count; ++i) out.values[i] = get16(p + wire::kHeaderBytes + 2 * i);
  return DecodeResult::Ok;
}

}  // namespace blaberus::hardware
