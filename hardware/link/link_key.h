#pragma once
// The link key both ends of a udp or serial link share (hardware/PROTOCOL.md, "key file"): 32
// bytes, kept in a file of 64 hex characters that only its owner may read. It keys the frames'
// MAC and the session ids, so whoever lacks it can neither command the robot nor fake its sensors.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace blaberus::hardware {

class LinkKey {
 public:
  static constexpr std::size_t kBytes = 32;  // crypto_auth_KEYBYTES

  // Reads a key file. Throws InputError (located at `path`) when the file is missing, not a
  // regular file, readable or writable by group or others, or not exactly 64 hex characters
  // (one trailing newline allowed).
  static LinkKey from_file(const std::string& path);
  // A fresh random key (blaberus hw keygen).
  static LinkKey generate();
  static LinkKey from_bytes(std::span<const std::uint8_t, kBytes> bytes);

  LinkKey(const LinkKey&) = default;
  LinkKey& operator=(const LinkKey&) = default;
  ~LinkKey();  // wipes the bytes

  std::span<const std::uint8_t, kBytes> bytes() const { return bytes_; }
  bool operator==(const LinkKey& other) const;  // constant time

 private:
  LinkKey() = default;
  std::array<std::uint8_t, kBytes> bytes_{};
};

// Writes `key` as 64 hex characters and a newline to a new file of mode 0600. Refuses to
// replace an existing file (InputError), so a keygen cannot destroy the key a board holds.
void write_key_file(const std::string& path, const LinkKey& key);

}  // namespace blaberus::hardware
