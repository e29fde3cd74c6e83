#pragma once
// Frames over UDP/IPv4: one frame per datagram. The socket is bound to the local address and
// takes datagrams from the configured peer only; anything else is counted and dropped before a
// single byte of it is parsed.
#include <netinet/in.h>

#include "link/byte_channel.h"
#include "link/link_config.h"

namespace blaberus::hardware {

class UdpChannel final : public ByteChannel {
 public:
  // Throws InputError for an address that is not an IPv4 dotted quad or a port out of range,
  // RunError when the socket cannot be made or bound (with the system's reason).
  explicit UdpChannel(const UdpConfig& config);
  ~UdpChannel() override;
  UdpChannel(const UdpChannel&) = delete;
  UdpChannel& operator=(const UdpChannel&) = delete;

  void send(std::span<const std::uint8_t> bytes) override;
  int receive(std::span<std::uint8_t> buffer, Clock::time_point deadline) override;
  std::uint64_t wrong_peer() const override { return wrong_peer_; }
  std::string describe() const override { return description_; }

  int local_port() const;  // the bound port (the ephemeral one when 0 was asked for)

 private:
  int fd_ = -1;
  sockaddr_in peer_{};
  std::uint64_t wrong_peer_ = 0;
  std::string description_;
};

}  // namespace blaberus::hardware
