#pragma once
// poll(2) on one descriptor until a steady-clock deadline, for the channels' receive.
#include <chrono>

namespace blaberus::hardware {

struct PollResult {
  bool ready = false;   // readable (or writable, when asked), or hung up: a read will not block
  bool hangup = false;  // the other end is gone (POLLHUP / POLLERR)
};

// Waits for `events` (POLLIN, POLLOUT) on `fd` until `deadline`; a deadline in the past checks
// without waiting. Retries on EINTR; throws RunError on a poll failure.
PollResult poll_until(int fd, short events, std::chrono::steady_clock::time_point deadline);

}  // namespace blaberus::hardware
