#pragma once
// Frames over a serial line: a byte stream, cut into frame candidates by SerialFramer. Writes
// never wait: what the driver cannot take now waits in a small output queue that every send
// and receive drains; a frame that does not fit in it is lost whole (never half-sent).
#include <vector>

#include "link/byte_channel.h"
#include "link/link_config.h"
#include "link/serial_framer.h"
#include "link/serial_port.h"

namespace blaberus::hardware {

class SerialChannel final : public ByteChannel {
 public:
  // Opens the device (SerialPort says how; a missing one throws RunError naming it).
  explicit SerialChannel(const SerialConfig& config);
  // Over a descriptor opened elsewhere and not closed here, e.g. a pty master (PtyPair).
  SerialChannel(int fd, std::string name);

  void send(std::span<const std::uint8_t> bytes) override;
  int receive(std::span<std::uint8_t> buffer, Clock::time_point deadline) override;
  std::string describe() const override { return "serial " + port_.name(); }

  std::uint64_t send_overruns() const { return send_overruns_; }  // frames lost to a full output queue

 private:
  void flush_pending();

  SerialPort port_;
  SerialFramer framer_;
  std::vector<std::uint8_t> pending_;  // fixed size; the first pending_size_ bytes wait to be written
  std::size_t pending_size_ = 0;
  std::uint64_t send_overruns_ = 0;
};

}  // namespace blaberus::hardware
