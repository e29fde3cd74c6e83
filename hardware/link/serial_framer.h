#pragma once
// Finds frames in a serial byte stream (hardware/PROTOCOL.md, "serial framing"). A candidate
// starts at the magic "RV"; the header's count says how long it is. A candidate whose CRC-32
// matches is taken whole; one that does not is still handed out (so the receiver counts it)
// but the search then resumes one byte after its magic, so a real frame hidden inside the
// bytes of a corrupted one is found. Bytes that cannot start a frame are skipped silently.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace blaberus::hardware {

class SerialFramer {
 public:
  SerialFramer();

  // Where the next bytes read from the line go (the buffer is compacted first), then commit()
  // how many were put there.
  std::span<std::uint8_t> write_area();
  void commit(std::size_t n);

  // The next frame candidate, or an empty span when more bytes are needed. The span is valid
  // until the next write_area().
  std::span<const std::uint8_t> next();

  std::size_t buffered() const { return end_ - begin_; }

 private:
  std::vector<std::uint8_t> buf_;
  std::size_t begin_ = 0;  // first byte not yet consumed
  std::size_t end_ = 0;    // one past the last byte read
};

}  // namespace blaberus::hardware
