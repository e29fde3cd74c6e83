#pragma once
// One open serial line, as a non-blocking descriptor to poll plus reads and writes that take
// what is there now. Real devices are opened and set to 8N1 without flow control through
// libserialport. Pseudo-terminals (/dev/pts/N: the board emulator, tests) are opened with
// termios instead: libserialport 0.1.1 looks every port up in /sys/class/tty, where ptys are not.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "link/link_config.h"

struct sp_port;

namespace blaberus::hardware {

class SerialPort {
 public:
  // Opens config.device at config.baud. Throws InputError for a baud rate <= 0, RunError naming
  // the device and the reason when it cannot be opened or configured.
  explicit SerialPort(const SerialConfig& config);
  // An already open descriptor (a pty master), made non-blocking; not closed here.
  SerialPort(int fd, std::string name);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  int fd() const { return fd_; }
  const std::string& name() const { return name_; }

  // The bytes there now (0 when none, or when the other end hung up).
  std::size_t read_some(std::span<std::uint8_t> out);
  // How many of `bytes` the driver took now (0 when its buffer is full or the line hung up).
  std::size_t write_some(std::span<const std::uint8_t> bytes);

 private:
  void open_with_libserialport(const SerialConfig& config);
  void open_pty(const SerialConfig& config);

  sp_port* port_ = nullptr;  // set when libserialport opened it
  int fd_ = -1;
  bool owns_fd_ = false;     // a pty opened here (libserialport closes its own)
  std::string name_;
};

}  // namespace blaberus::hardware
