#include "link/pty_pair.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/errors.h"

namespace blaberus::hardware {

PtyPair::PtyPair() {
  termios raw{};
  ::cfmakeraw(&raw);
  raw.c_cflag |= CLOCAL | CREAD;
  if (::openpty(&master_, &slave_, nullptr, &raw, nullptr) != 0)
    throw RunError(std::string("cannot open a pseudo-terminal pair: ") + std::strerror(errno));
  ::fcntl(master_, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave_, F_SETFD, FD_CLOEXEC);
  const char* name = ::ttyname(slave_);
  slave_path_ = name != nullptr ? name : "";
  if (slave_path_.empty()) {
    ::close(master_);
    ::close(slave_);
    throw RunError("cannot name the pseudo-terminal's slave end");
  }
}

PtyPair::~PtyPair() {
  ::close(master_);
  ::close(slave_);
}

}  // namespace blaberus::hardware
