#pragma once
// A progress bar for long tasks on a terminal; silent when stderr is not a TTY (CI, pipes), so
// logs stay clean.
#include <chrono>
#include <cstddef>
#include <string>

namespace blaberus {

class Progress {
 public:
  explicit Progress(bool enabled = stderr_is_terminal());
  void update(const std::string& label, std::size_t done, std::size_t total);
  void finish();
  static bool stderr_is_terminal();

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace blaberus
