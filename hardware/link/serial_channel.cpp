#include "link/serial_channel.h"

#include <poll.h>

#include <algorithm>
#include <cstring>
#include <thread>

#include "link/poll_wait.h"
#include "link/wire.h"

namespace blaberus::hardware {

namespace {
constexpr std::size_t kPendingBytes = 4 * wire::kMaxFrameBytes;
}

SerialChannel::SerialChannel(const SerialConfig& config) : port_(config), pending_(kPendingBytes) {}

SerialChannel::SerialChannel(int fd, std::string name) : port_(fd, std::move(name)), pending_(kPendingBytes) {}

void SerialChannel::flush_pending() {
  if (pending_size_ == 0) return;
  const std::size_t n = port_.write_some(std::span<const std::uint8_t>(pending_).first(pending_size_));
  std::memmove(pending_.data(), pending_.data() + n, pending_size_ - n);
  pending_size_ -= n;
}

void SerialChannel::send(std::span<const std::uint8_t> bytes) {
  flush_pending();
  std::span<const std::uint8_t> rest = bytes;
  if (pending_size_ == 0) rest = bytes.subspan(port_.write_some(bytes));
  if (rest.empty()) return;
  // Queued behind earlier bytes, or the remainder of a frame the driver took in part (which
  // always fits: the queue was empty).
  if (pending_size_ + rest.size() > pending_.size()) {
    ++send_overruns_;
    return;
  }
  std::copy(rest.begin(), rest.end(), pending_.begin() + static_cast<std::ptrdiff_t>(pending_size_));
  pending_size_ += rest.size();
}

int SerialChannel::receive(std::span<std::uint8_t> buffer, Clock::time_point deadline) {
  bool hung_up = false;
  for (;;) {
    flush_pending();
    const auto candidate = framer_.next();
    if (!candidate.empty()) {
      const std::size_t n = std::min(candidate.size(), buffer.size());
      std::copy_n(candidate.begin(), n, buffer.begin());
      return static_cast<int>(n);
    }
    const std::size_t got = port_.read_some(framer_.write_area());
    if (got > 0) {
      framer_.commit(got);
      continue;
    }
    if (hung_up) {
      // Nobody at the other end: poll would report that at once, again and again.
      std::this_thread::sleep_until(deadline);
      return 0;
    }
    const short events = static_cast<short>(POLLIN | (pending_size_ > 0 ? POLLOUT : 0));
    const PollResult r = poll_until(port_.fd(), events, deadline);
    if (!r.ready) return 0;
    hung_up = r.hangup;
  }
}

}  // namespace blaberus::hardware
