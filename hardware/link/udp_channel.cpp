#include "link/udp_channel.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fmt/format.h>

#include "common/errors.h"
#include "link/poll_wait.h"

namespace blaberus::hardware {

namespace {

sockaddr_in parse_address(const std::string& address, int port, bool port_zero_ok, const char* what) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  if (::inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1)
    throw InputError(fmt::format("udp {} address '{}' is not an IPv4 address (write it as four numbers, 192.168.1.20)", what,
                                 address));
  if (port < (port_zero_ok ? 0 : 1) || port > 65535)
    throw InputError(fmt::format("udp {} port {} is out of range ({}..65535)", what, port, port_zero_ok ? 0 : 1));
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  return a;
}

// Errors a send can meet on a live network that may clear by themselves: the frame is lost.
bool transient_send_error(int e) {
  return e == EAGAIN || e == EWOULDBLOCK || e == ENOBUFS || e == ECONNREFUSED || e == ENETUNREACH ||
         e == EHOSTUNREACH || e == ENETDOWN || e == EHOSTDOWN || e == EINTR;
}

}  // namespace

UdpChannel::UdpChannel(const UdpConfig& config) {
  const sockaddr_in local = parse_address(config.local_address, config.local_port, true, "local");
  peer_ = parse_address(config.peer_address, config.peer_port, false, "peer");
  description_ = fmt::format("udp {}:{}", config.peer_address, config.peer_port);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw RunError(fmt::format("{}: cannot make a udp socket: {}", description_, std::strerror(errno)));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw RunError(fmt::format("cannot bind udp {}:{} (for the board at {}:{}): {}", config.local_address,
                               config.local_port, config.peer_address, config.peer_port, std::strerror(e)));
  }
}

UdpChannel::~UdpChannel() {
  if (fd_ >= 0) ::close(fd_);
}

int UdpChannel::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return 0;
  return ntohs(a.sin_port);
}

void UdpChannel::send(std::span<const std::uint8_t> bytes) {
  const ssize_t n =
      ::sendto(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_);
  if (n < 0 && !transient_send_error(errno))
    throw RunError(fmt::format("{}: cannot send: {}", description_, std::strerror(errno)));
}

int UdpChannel::receive(std::span<std::uint8_t> buffer, Clock::time_point deadline) {
  for (;;) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n >= 0) {
      if (from.sin_family != AF_INET || from.sin_addr.s_addr != peer_.sin_addr.s_addr || from.sin_port != peer_.sin_port) {
        ++wrong_peer_;
        continue;
      }
      if (n == 0) continue;  // an empty datagram carries no frame, not even a malformed one
      return static_cast<int>(n);
    }
    if (errno == EINTR) continue;
    // An ICMP error from an earlier send (ECONNREFUSED) is not a datagram: look again.
    if (errno == ECONNREFUSED) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK)
      throw RunError(fmt::format("{}: cannot receive: {}", description_, std::strerror(errno)));
    if (!poll_until(fd_, POLLIN, deadline).ready) return 0;
  }
}

}  // namespace blaberus::hardware
