// The frame codec of hardware/PROTOCOL.md: every frame type survives a round trip, and every
// kind of damage is refused for the right reason, checked in the documented order.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "link/board.h"
#include "link/frame.h"
#include "link/session.h"
#include "link/wire.h"

namespace blaberus::hardware {
namespace {

LinkKey key_of(std::uint8_t seed) {
  std::array<std::uint8_t, LinkKey::kBytes> b{};
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(seed + 7 * i);
  return LinkKey::from_bytes(b);
}

std::vector<std::uint8_t> encode(FrameType type, std::uint64_t session, std::uint32_t seq, std::uint16_t flags,
                                 const std::vector<std::uint16_t>& values, const LinkKey& key) {
  std::vector<std::uint8_t> out(wire::kMaxFrameBytes);
  out.resize(encode_frame(out, type, session, seq, flags, values, key));
  return out;
}

TEST(HardwareLinkProtocol, LayoutIsTheDocumentedOne) {
  const LinkKey key = key_of(1);
  const auto f = encode(FrameType::Command, 0x0102030405060708ull, 0x0A0B0C0Du, 0x0001, {0x1234, 0xFFFF}, key);
  ASSERT_EQ(f.size(), 24u + 2 * 2 + 4 + 32);
  EXPECT_EQ(f[0], 0x52);
  EXPECT_EQ(f[1], 0x56);
  EXPECT_EQ(f[2], 1);  // version
  EXPECT_EQ(f[3], 3);  // Command
  EXPECT_EQ(f[4], 0x08);  // session, little-endian
  EXPECT_EQ(f[11], 0x01);
  EXPECT_EQ(f[12], 0x0D);  // sequence
  EXPECT_EQ(f[15], 0x0A);
  EXPECT_EQ(f[16], 0x01);  // flags
  EXPECT_EQ(f[18], 2);     // count
  EXPECT_EQ(f[19], 0);
  for (int i = 20; i < 24; ++i) EXPECT_EQ(f[static_cast<std::size_t>(i)], 0) << "reserved byte " << i;
  EXPECT_EQ(f[24], 0x34);
  EXPECT_EQ(f[25], 0x12);
  EXPECT_EQ(f[26], 0xFF);
  EXPECT_TRUE(frame_crc_ok(f));
  EXPECT_EQ(wire::frame_bytes(96), 252u);
}

TEST(HardwareLinkProtocol, EveryTypeRoundTrips) {
  const LinkKey key = key_of(2);
  std::vector<std::uint16_t> duties(96);
  for (std::size_t i = 0; i < duties.size(); ++i) duties[i] = static_cast<std::uint16_t>(i * 683);
  duties[5] = kDutyFull;
  std::vector<std::uint16_t> welcome(wire::kWelcomeValues, 0xBEEF);
  const struct {
    FrameType type;
    std::uint64_t session;
    std::uint32_t seq;
    std::uint16_t flags;
    std::vector<std::uint16_t> values;
  } cases[] = {
      {FrameType::Hello, 0, 0, 0, std::vector<std::uint16_t>(wire::kHelloValues, 0x5A5A)},
      {FrameType::Welcome, 0, 0, 0, welcome},
      {FrameType::Command, 77, 1, wire::kCommandEstop, duties},
      {FrameType::Sensor, 77, 4000000000u, wire::kStatusSafeState | wire::kStatusWatchdogTripped, duties},
      {FrameType::Heartbeat, ~0ull, 9, 0, {}},
  };
  Frame out;
  for (const auto& c : cases) {
    const auto bytes = encode(c.type, c.session, c.seq, c.flags, c.values, key);
    ASSERT_EQ(decode_frame(bytes, key, out), DecodeResult::Ok) << static_cast<int>(c.type);
    EXPECT_EQ(out.type, c.type);
    EXPECT_EQ(out.session, c.session);
    EXPECT_EQ(out.sequence, c.seq);
    EXPECT_EQ(out.flags, c.flags);
    EXPECT_EQ(out.values, c.values);
  }
}

TEST(HardwareLinkProtocol, AnyFlippedBitBeforeTheMacIsRefusedForItsField) {
  const LinkKey key = key_of(3);
  const auto good = encode(FrameType::Sensor, 5, 6, 2, {1, 2, 3, 4, 5}, key);
  const std::size_t mac_at = good.size() - wire::kMacBytes;
  Frame out;
  for (std::size_t byte = 0; byte < mac_at; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = good;
      bad[byte] ^= static_cast<std::uint8_t>(1u << bit);
      DecodeResult want = DecodeResult::BadCrc;
      if (byte < 2 || byte == wire::kOffsetCount || byte == wire::kOffsetCount + 1) want = DecodeResult::Malformed;
      if (byte == wire::kOffsetVersion) want = DecodeResult::BadVersion;
      EXPECT_EQ(decode_frame(bad, key, out), want) << "byte " << byte << " bit " << bit;
    }
  }
}

TEST(HardwareLinkProtocol, AFlippedMacByteOrAnotherKeyFailsTheMac) {
  const LinkKey key = key_of(4);
  const auto good = encode(FrameType::Command, 5, 6, 0, {100, 200}, key);
  Frame out;
  for (std::size_t byte = good.size() - wire::kMacBytes; byte < good.size(); ++byte) {
    auto bad = good;
    bad[byte] ^= 0x10;
    EXPECT_EQ(decode_frame(bad, key, out), DecodeResult::BadMac) << "byte " << byte;
  }
  const auto forged = encode(FrameType::Command, 5, 6, 0, {100, 200}, key_of(5));
  EXPECT_TRUE(frame_crc_ok(forged));
  EXPECT_EQ(decode_frame(forged, key, out), DecodeResult::BadMac);
}

TEST(HardwareLinkProtocol, AnotherVersionIsRefusedBeforeItsCrc) {
  const LinkKey key = key_of(6);
  auto f = encode(FrameType::Heartbeat, 5, 6, 0, {}, key);
  f[wire::kOffsetVersion] = 2;
  Frame out;
  EXPECT_EQ(decode_frame(f, key, out), DecodeResult::BadVersion);
}

TEST(HardwareLinkProtocol, TruncatedOrPaddedFramesAreMalformed) {
  const LinkKey key = key_of(7);
  const auto f = encode(FrameType::Sensor, 5, 6, 0, {1, 2, 3}, key);
  Frame out;
  for (std::size_t n = 0; n < f.size(); ++n)
    EXPECT_EQ(decode_frame(std::span<const std::uint8_t>(f).first(n), key, out), DecodeResult::Malformed) << n;
  auto longer = f;
  longer.push_back(0);
  EXPECT_EQ(decode_frame(longer, key, out), DecodeResult::Malformed);
}

TEST(HardwareLinkProtocol, AnAuthenticFrameOfAnUnknownTypeIsMalformed) {
  const LinkKey key = key_of(8);
  const auto f = encode(static_cast<FrameType>(9), 5, 6, 0, {}, key);
  Frame out;
  EXPECT_EQ(decode_frame(f, key, out), DecodeResult::Malformed);
}

TEST(HardwareLinkProtocol, TooManyValuesOrTooSmallABufferIsRefusedOnEncode) {
  const LinkKey key = key_of(9);
  std::vector<std::uint8_t> out(wire::kMaxFrameBytes + 100);
  const std::vector<std::uint16_t> many(wire::kMaxValues + 1);
  EXPECT_THROW(encode_frame(out, FrameType::Command, 1, 1, 0, many, key), std::length_error);
  std::vector<std::uint8_t> small(wire::frame_bytes(3) - 1);
  const std::vector<std::uint16_t> three(3);
  EXPECT_THROW(encode_frame(small, FrameType::Command, 1, 1, 0, three, key), std::length_error);
}

TEST(HardwareLinkProtocol, SessionIdsDependOnBothNoncesAndTheKey) {
  const LinkKey key = key_of(10);
  const Nonce a = random_nonce(), b = random_nonce(), c = random_nonce();
  const auto ab = derive_session_id(key, a, b);
  EXPECT_NE(ab, 0u);
  EXPECT_EQ(ab, derive_session_id(key, a, b));
  EXPECT_NE(ab, derive_session_id(key, a, c));
  EXPECT_NE(ab, derive_session_id(key, c, b));
  EXPECT_NE(ab, derive_session_id(key, b, a));
  EXPECT_NE(ab, derive_session_id(key_of(11), a, b));
  std::array<std::uint16_t, wire::kNonceValues> v{};
  nonce_to_values(a, v);
  EXPECT_EQ(nonce_from_values(v), a);
}

TEST(HardwareLinkProtocol, SequenceGuardAcceptsOnlyNewerFramesOfItsSession) {
  SequenceGuard g;
  EXPECT_EQ(g.admit(42, 1), SequenceGuard::Verdict::StaleSession);  // no session yet
  g.start(42);
  EXPECT_EQ(g.admit(42, 1), SequenceGuard::Verdict::Accept);
  EXPECT_EQ(g.admit(42, 1), SequenceGuard::Verdict::Replayed);
  EXPECT_EQ(g.admit(42, 5), SequenceGuard::Verdict::Accept);
  EXPECT_EQ(g.admit(42, 3), SequenceGuard::Verdict::Replayed);
  EXPECT_EQ(g.admit(43, 9), SequenceGuard::Verdict::StaleSession);
  g.start(43);
  EXPECT_EQ(g.admit(42, 9), SequenceGuard::Verdict::StaleSession);
  EXPECT_EQ(g.admit(43, 1), SequenceGuard::Verdict::Accept);
}

TEST(HardwareLinkProtocol, NonceHistoryRefusesRepeatsAndForgetsOnlyTheOldest) {
  NonceHistory h;
  const Nonce first = random_nonce();
  EXPECT_TRUE(h.remember(first));
  EXPECT_FALSE(h.remember(first));
  std::vector<Nonce> later;
  for (std::size_t i = 0; i + 1 < NonceHistory::kCapacity; ++i) later.push_back(random_nonce());
  for (const auto& n : later) EXPECT_TRUE(h.remember(n));
  EXPECT_FALSE(h.remember(first));  // still among the newest kCapacity
  EXPECT_TRUE(h.remember(random_nonce()));  // pushes `first` out
  EXPECT_TRUE(h.remember(first));
  EXPECT_FALSE(h.remember(later.back()));
}

}  // namespace
}  // namespace blaberus::hardware
