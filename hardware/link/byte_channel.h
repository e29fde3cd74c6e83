#pragma once
// What carries frames between the controller and a board, without knowing what they mean: one
// datagram or one serial frame candidate at a time. Non-blocking apart from the wait a receive
// is given: channels wait with poll(2) until the deadline, never longer.
#include <chrono>
#include <cstdint>
#include <span>
#include <string>

namespace blaberus::hardware {

class ByteChannel {
 public:
  using Clock = std::chrono::steady_clock;

  virtual ~ByteChannel() = default;

  // Hands one frame to the transport. Never waits: when the transport cannot take it now (a
  // full socket or serial buffer, an unreachable peer) the frame is lost, as on a noisy line;
  // the receiver's watchdog deals with that. Throws RunError only for what cannot get better.
  virtual void send(std::span<const std::uint8_t> bytes) = 0;

  // The bytes of one datagram or serial frame candidate, copied into `buffer` (give it
  // wire::kMaxFrameBytes + 1 bytes, so an over-long datagram shows as one). Waits until one
  // arrives or `deadline` passes (a deadline in the past: takes what is there, does not wait).
  // Returns the number of bytes, 0 when nothing arrived in time.
  virtual int receive(std::span<std::uint8_t> buffer, Clock::time_point deadline) = 0;

  // Datagrams dropped because they came from another address or port than the peer's (udp).
  virtual std::uint64_t wrong_peer() const { return 0; }

  virtual std::string describe() const = 0;  // "udp 127.0.0.1:47000", "serial /dev/ttyUSB0"
};

}  // namespace blaberus::hardware
