#include "link/serial_port.h"

#include <fcntl.h>
#include <libserialport.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fmt/format.h>

#include "common/errors.h"

namespace blaberus::hardware {

namespace {

std::string sp_message() {
  char* m = sp_last_error_message();
  std::string s = m != nullptr ? m : "unknown error";
  sp_free_error_message(m);
  return s;
}

// Unix98 pty slaves have majors 136..143 (Documentation/admin-guide/devices.txt).
bool is_pty(const std::string& device) {
  struct stat st {};
  if (::stat(device.c_str(), &st) != 0 || !S_ISCHR(st.st_mode)) return false;
  const unsigned m = major(st.st_rdev);
  return m >= 136 && m <= 143;
}

void set_nonblocking(int fd, const std::string& name) {
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) != 0)
    throw RunError(fmt::format("serial {}: cannot make it non-blocking: {}", name, std::strerror(errno)));
}

}  // namespace

SerialPort::SerialPort(const SerialConfig& config) : name_(config.device) {
  if (config.baud <= 0) throw InputError(fmt::format("serial {}: baud rate {} is not a rate", config.device, config.baud));
  if (is_pty(config.device))
    open_pty(config);
  else
    open_with_libserialport(config);
}

SerialPort::SerialPort(int fd, std::string name) : fd_(fd), name_(std::move(name)) { set_nonblocking(fd_, name_); }

SerialPort::~SerialPort() {
  if (port_ != nullptr) {
    sp_close(port_);
    sp_free_port(port_);
  }
  if (owns_fd_ && fd_ >= 0) ::close(fd_);
}

void SerialPort::open_with_libserialport(const SerialConfig& config) {
  const std::string& dev = config.device;
  const sp_return found = sp_get_port_by_name(dev.c_str(), &port_);
  if (found != SP_OK) {
    port_ = nullptr;
    // libserialport's own message for a path it does not know is errno's leftover: say more.
    std::string why = sp_message();
    struct stat st {};
    if (::stat(dev.c_str(), &st) != 0)
      why = fmt::format("{} (is the board plugged in, and is this its device?)", std::strerror(errno));
    else if (found == SP_ERR_ARG)
      why = "it is not a serial port the system lists in /sys/class/tty";
    throw RunError(fmt::format("cannot open serial device {}: {}", dev, why));
  }
  if (sp_open(port_, SP_MODE_READ_WRITE) != SP_OK) {
    const std::string why = sp_message();
    sp_free_port(port_);
    port_ = nullptr;
    throw RunError(fmt::format("cannot open serial device {}: {}", dev, why));
  }
  const auto check = [&](sp_return rc, const std::string& what) {
    if (rc == SP_OK) return;
    const std::string why = sp_message();
    sp_close(port_);
    sp_free_port(port_);
    port_ = nullptr;
    throw RunError(fmt::format("serial device {}: cannot set {}: {}", dev, what, why));
  };
  check(sp_set_baudrate(port_, config.baud), fmt::format("{} baud", config.baud));
  check(sp_set_bits(port_, 8), "8 data bits");
  check(sp_set_parity(port_, SP_PARITY_NONE), "no parity");
  check(sp_set_stopbits(port_, 1), "1 stop bit");
  check(sp_set_flowcontrol(port_, SP_FLOWCONTROL_NONE), "no flow control");
  check(sp_get_port_handle(port_, &fd_), "up polling (no descriptor)");
}

void SerialPort::open_pty(const SerialConfig& config) {
  const int fd = ::open(config.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw RunError(fmt::format("cannot open serial device {}: {}", config.device, std::strerror(errno)));
  // Raw bytes both ways. A pty has no line rate: the baud rate is not set.
  termios t{};
  const char* failed = nullptr;
  if (::tcgetattr(fd, &t) != 0) {
    failed = "read its settings";
  } else {
    ::cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    if (::tcsetattr(fd, TCSANOW, &t) != 0) failed = "make it raw";
  }
  if (failed != nullptr) {
    const int e = errno;
    ::close(fd);
    throw RunError(fmt::format("serial device {}: cannot {}: {}", config.device, failed, std::strerror(e)));
  }
  fd_ = fd;
  owns_fd_ = true;
}

std::size_t SerialPort::read_some(std::span<std::uint8_t> out) {
  if (out.empty()) return 0;
  if (port_ != nullptr) {
    const int n = sp_nonblocking_read(port_, out.data(), out.size());
    if (n < 0) throw RunError(fmt::format("serial {}: read failed: {}", name_, sp_message()));
    return static_cast<std::size_t>(n);
  }
  for (;;) {
    const ssize_t n = ::read(fd_, out.data(), out.size());
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno == EINTR) continue;
    // EIO: the other side of a pty is closed; like an unplugged cable, nothing arrives.
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EIO) return 0;
    throw RunError(fmt::format("serial {}: read failed: {}", name_, std::strerror(errno)));
  }
}

std::size_t SerialPort::write_some(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return 0;
  if (port_ != nullptr) {
    const int n = sp_nonblocking_write(port_, bytes.data(), bytes.size());
    if (n < 0) throw RunError(fmt::format("serial {}: write failed: {}", name_, sp_message()));
    return static_cast<std::size_t>(n);
  }
  for (;;) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EIO) return 0;
    throw RunError(fmt::format("serial {}: write failed: {}", name_, std::strerror(errno)));
  }
}

}  // namespace blaberus::hardware
