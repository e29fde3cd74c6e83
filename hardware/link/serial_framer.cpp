#include "link/serial_framer.h"

#include <algorithm>
#include <cstring>

#include "link/frame.h"
#include "link/wire.h"

namespace blaberus::hardware {

// Room for a whole candidate that is still arriving plus a few frames read at once.
SerialFramer::SerialFramer() : buf_(4 * wire::kMaxFrameBytes) {}

std::span<std::uint8_t> SerialFramer::write_area() {
  if (begin_ > 0) {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  return std::span<std::uint8_t>(buf_).subspan(end_);
}

void SerialFramer::commit(std::size_t n) { end_ = std::min(end_ + n, buf_.size()); }

std::span<const std::uint8_t> SerialFramer::next() {
  // Skip to the next magic. A lone 'R' at the end may be the first half of one: keep it.
  const std::uint8_t* p = buf_.data();
  while (begin_ < end_ && !(p[begin_] == wire::kMagic0 && (begin_ + 1 == end_ || p[begin_ + 1] == wire::kMagic1)))
    ++begin_;
  if (end_ - begin_ < wire::kHeaderBytes) return {};
  const std::span<const std::uint8_t> from_magic(p + begin_, end_ - begin_);
  const std::size_t size = frame_size_from_header(from_magic);
  if (size == 0) {
    // The magic, but a count no frame has: a header-sized candidate, counted as malformed.
    ++begin_;
    return from_magic.first(wire::kHeaderBytes);
  }
  // Not whole yet: wait. There is always room for the rest (the buffer holds 4 maximal frames
  // and less than one is kept between reads).
  if (from_magic.size() < size) return {};
  const auto candidate = from_magic.first(size);
  begin_ += frame_crc_ok(candidate) ? size : 1;
  return candidate;
}

}  // namespace blaberus::hardware
