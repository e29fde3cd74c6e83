#pragma once
// A pseudo-terminal pair standing in for a serial cable: the board emulator (or a test) talks on
// the master descriptor while the controller opens slave_path() as its serial device.
#include <string>

namespace blaberus::hardware {

class PtyPair {
 public:
  // Opens both ends, raw (no echo, no line editing). Throws RunError when no pty is available.
  PtyPair();
  ~PtyPair();
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;

  int master_fd() const { return master_; }
  const std::string& slave_path() const { return slave_path_; }  // /dev/pts/N

 private:
  int master_ = -1;
  // Kept open for the pair's lifetime: the master then never sees a hang-up while the
  // controller's side is closed and reopened, and the raw settings stay.
  int slave_ = -1;
  std::string slave_path_;
};

}  // namespace blaberus::hardware
