#pragma once
// Sessions and replay protection (hardware/PROTOCOL.md, "session"). Each side draws a fresh
// random nonce per handshake; the session id is a keyed BLAKE2b of both, so a restart of either
// side yields a new id and nothing captured before it can be accepted again. Within a session
// each direction's sequence numbers strictly increase.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "link/link_key.h"
#include "link/wire.h"

namespace blaberus::hardware {

using Nonce = std::array<std::uint8_t, wire::kNonceBytes>;

Nonce random_nonce();

// The first 8 bytes (little-endian) of BLAKE2b keyed with the link key over
// client_nonce || board_nonce. Never 0, the id handshake frames carry (a 0 becomes 1).
std::uint64_t derive_session_id(const LinkKey& key, const Nonce& client, const Nonce& board);

// A nonce as the 8 u16 values a frame carries (little-endian byte pairs), and back.
void nonce_to_values(const Nonce& nonce, std::span<std::uint16_t, wire::kNonceValues> out);
Nonce nonce_from_values(std::span<const std::uint16_t, wire::kNonceValues> values);

// The receiving side of one direction of a session: which frames may be accepted.
class SequenceGuard {
 public:
  enum class Verdict { Accept, StaleSession, Replayed };

  void start(std::uint64_t session) {
    session_ = session;
    last_ = 0;
  }
  void stop() { session_ = 0; }  // no session: every frame is stale
  std::uint64_t session() const { return session_; }

  // Judges a frame that passed its MAC; an accepted frame's sequence becomes the last one.
  Verdict admit(std::uint64_t session, std::uint32_t sequence) {
    if (session_ == 0 || session != session_) return Verdict::StaleSession;
    if (sequence <= last_) return Verdict::Replayed;
    last_ = sequence;
    return Verdict::Accept;
  }

 private:
  std::uint64_t session_ = 0;
  std::uint32_t last_ = 0;
};

// The board's memory of the client nonces it has answered, so a replayed Hello cannot reset its
// session. Keeps the newest kCapacity; older ones are forgotten (PROTOCOL.md says what that allows).
class NonceHistory {
 public:
  static constexpr std::size_t kCapacity = 512;

  NonceHistory() { nonces_.reserve(kCapacity); }
  // True (and remembered) when `nonce` was not seen; false for a repeat.
  bool remember(const Nonce& nonce);

 private:
  std::vector<Nonce> nonces_;  // a ring once full
  std::size_t next_ = 0;
};

}  // namespace blaberus::hardware
