#include "link/link_key.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>

#include "common/errors.h"
#include "link/sodium_init.h"

namespace blaberus::hardware {

static_assert(LinkKey::kBytes == crypto_auth_KEYBYTES);
static_assert(LinkKey::kBytes >= crypto_generichash_KEYBYTES_MIN && LinkKey::kBytes <= crypto_generichash_KEYBYTES_MAX);

namespace {

constexpr std::size_t kHexChars = 2 * LinkKey::kBytes;
const char* const kKeyHint = "a key file holds 64 hex characters (32 random bytes), written by `blaberus hw keygen FILE` (mode 0600)";

[[noreturn]] void refuse(const std::string& path, const std::string& message, const std::string& hint = {}) {
  throw InputError(SourceLoc{path}, "", message, hint);
}

// Closes the descriptor on every way out.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// The key's text: the whole file when it is short enough to be a key (one byte more is read,
// so a longer file is seen as too long).
std::string read_key_text(const std::string& path) {
  // O_NONBLOCK: a fifo in the key's place must not hang the open.
  Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (f.fd < 0) {
    if (errno == ENOENT) refuse(path, "the link key file does not exist", kKeyHint);
    refuse(path, fmt::format("cannot open the link key file: {}", std::strerror(errno)));
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) refuse(path, fmt::format("cannot stat the link key file: {}", std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) refuse(path, "the link key is not a regular file");
  const unsigned mode = st.st_mode & 07777u;
  if ((mode & 077u) != 0) {
    const char* what = (mode & 044u) != 0 ? "readable" : "writable";
    refuse(path, fmt::format("the link key is {} by others (mode {:04o}); the key must be readable only by its owner: chmod 600 {}",
                             what, mode, path));
  }
  std::string text(kHexChars + 2, '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(f.fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) refuse(path, fmt::format("cannot read the link key file: {}", std::strerror(errno)));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  return text;
}

}  // namespace

LinkKey::~LinkKey() { sodium_memzero(bytes_.data(), bytes_.size()); }

bool LinkKey::operator==(const LinkKey& other) const {
  return sodium_memcmp(bytes_.data(), other.bytes_.data(), kBytes) == 0;
}

LinkKey LinkKey::from_bytes(std::span<const std::uint8_t, kBytes> bytes) {
  LinkKey key;
  std::memcpy(key.bytes_.data(), bytes.data(), kBytes);
  return key;
}

LinkKey LinkKey::generate() {
  require_sodium();
  LinkKey key;
  randombytes_buf(key.bytes_.data(), kBytes);
  return key;
}

LinkKey LinkKey::from_file(const std::string& path) {
  require_sodium();
  std::string text = read_key_text(path);
  std::size_t chars = text.size();
  if (chars > 0 && text[chars - 1] == '\n') --chars;
  for (std::size_t i = 0; i < chars; ++i) {
    if (std::isxdigit(static_cast<unsigned char>(text[i])) == 0) {
      sodium_memzero(text.data(), text.size());
      refuse(path, fmt::format("the link key holds a character that is not a hex digit (byte {} of the file)", i + 1), kKeyHint);
    }
  }
  if (chars != kHexChars) {
    sodium_memzero(text.data(), text.size());
    refuse(path, fmt::format("the link key has {} hex characters; a key has exactly {}", chars, kHexChars), kKeyHint);
  }
  LinkKey key;
  std::size_t bin_len = 0;
  const char* end = nullptr;
  const int rc = sodium_hex2bin(key.bytes_.data(), kBytes, text.data(), chars, nullptr, &bin_len, &end);
  sodium_memzero(text.data(), text.size());
  if (rc != 0 || bin_len != kBytes) refuse(path, "the link key is not 64 hex characters", kKeyHint);
  return key;
}

void write_key_file(const std::string& path, const LinkKey& key) {
  require_sodium();
  // O_EXCL: never replace a key another machine may already hold.
  Fd f{::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600)};
  if (f.fd < 0) {
    if (errno == EEXIST) refuse(path, "a file is already there; not replacing it (a board may hold that key)");
    refuse(path, fmt::format("cannot create the link key file: {}", std::strerror(errno)));
  }
  // The umask only ever removes bits; this makes the mode exactly 0600 whatever it was.
  if (::fchmod(f.fd, 0600) != 0) throw RunError(fmt::format("cannot chmod 600 {}: {}", path, std::strerror(errno)));
  char hex[kHexChars + 1];
  sodium_bin2hex(hex, sizeof hex, key.bytes().data(), LinkKey::kBytes);
  std::string text(hex, kHexChars);
  text += '\n';
  sodium_memzero(hex, sizeof hex);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(f.fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      sodium_memzero(text.data(), text.size());
      throw RunError(fmt::format("cannot write the link key to {}: {}", path, std::strerror(errno)));
    }
    done += static_cast<std::size_t>(n);
  }
  sodium_memzero(text.data(), text.size());
  if (::fsync(f.fd) != 0) throw RunError(fmt::format("cannot sync the link key file {}: {}", path, std::strerror(errno)));
}

}  // namespace blaberus::hardware
