#include "link/session.h"

#include <sodium.h>

#include <algorithm>

#include "link/sodium_init.h"

namespace blaberus::hardware {

Nonce random_nonce() {
  require_sodium();
  Nonce n;
  randombytes_buf(n.data(), n.size());
  return n;
}

std::uint64_t derive_session_id(const LinkKey& key, const Nonce& client, const Nonce& board) {
  std::array<std::uint8_t, 2 * wire::kNonceBytes> input;
  std::copy(client.begin(), client.end(), input.begin());
  std::copy(board.begin(), board.end(), input.begin() + wire::kNonceBytes);
  // BLAKE2b's shortest output is 16 bytes; the id is the first 8 of its default 32.
  std::array<std::uint8_t, crypto_generichash_BYTES> hash;
  crypto_generichash(hash.data(), hash.size(), input.data(), input.size(), key.bytes().data(), key.bytes().size());
  std::uint64_t id = 0;
  for (int i = 7; i >= 0; --i) id = (id << 8) | hash[static_cast<std::size_t>(i)];
  return id == 0 ? 1 : id;
}

void nonce_to_values(const Nonce& nonce, std::span<std::uint16_t, wire::kNonceValues> out) {
  for (std::size_t i = 0; i < wire::kNonceValues; ++i)
    out[i] = static_cast<std::uint16_t>(nonce[2 * i] | (nonce[2 * i + 1] << 8));
}

Nonce nonce_from_values(std::span<const std::uint16_t, wire::kNonceValues> values) {
  Nonce n;
  for (std::size_t i = 0; i < wire::kNonceValues; ++i) {
    n[2 * i] = static_cast<std::uint8_t>(values[i]);
    n[2 * i + 1] = static_cast<std::uint8_t>(values[i] >> 8);
  }
  return n;
}

bool NonceHistory::remember(const Nonce& nonce) {
  // A linear scan of 512 × 16 bytes, once per Hello: nothing on the command path.
  if (std::find(nonces_.begin(), nonces_.end(), nonce) != nonces_.end()) return false;
  if (nonces_.size() < kCapacity) {
    nonces_.push_back(nonce);
  } else {
    nonces_[next_] = nonce;
    next_ = (next_ + 1) % kCapacity;
  }
  return true;
}

}  // namespace blaberus::hardware
