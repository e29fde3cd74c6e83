#include "link/poll_wait.h"

#include <poll.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "common/errors.h"

namespace blaberus::hardware {

PollResult poll_until(int fd, short events, std::chrono::steady_clock::time_point deadline) {
  using namespace std::chrono;
  for (;;) {
    // ppoll: a timespec, so a loop at 1 kHz can wait for a fraction of a millisecond.
    // Compared before subtracting: a deadline of time_point::min() must not overflow.
    const auto now = steady_clock::now();
    const auto left = deadline > now ? duration_cast<nanoseconds>(deadline - now) : nanoseconds(0);
    timespec ts{};
    if (left.count() > 0) {
      ts.tv_sec = static_cast<time_t>(left.count() / 1'000'000'000);
      ts.tv_nsec = static_cast<long>(left.count() % 1'000'000'000);
    }
    pollfd p{fd, events, 0};
    const int n = ::ppoll(&p, 1, &ts, nullptr);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw RunError(std::string("poll failed: ") + std::strerror(errno));
    PollResult r;
    r.hangup = (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
    r.ready = n > 0;
    return r;
  }
}

}  // namespace blaberus::hardware
