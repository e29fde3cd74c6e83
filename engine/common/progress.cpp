#include "common/progress.h"

#include <cstdio>
#include <fmt/format.h>
#include <unistd.h>

namespace blaberus {

Progress::Progress(bool enabled) : enabled_(enabled) {}

bool Progress::stderr_is_terminal() { return isatty(fileno(stderr)) == 1; }

void Progress::update(const std::string& label, std::size_t done, std::size_t total) {
  if (!enabled_ || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  // Redrawing more than ~20 times a second costs time and shows nothing more.
  if (done < total && now - last_ < std::chrono::milliseconds(50)) return;
  last_ = now;
  constexpr int kWidth = 30;
  const double f = static_cast<double>(done) / static_cast<double>(total);
  const int filled = static_cast<int>(f * kWidth);
  fmt::print(stderr, "\r{:<24} [{}{}] {:5.1f}%", label.substr(0, 24), std::string(static_cast<std::size_t>(filled), '#'),
             std::string(static_cast<std::size_t>(kWidth - filled), '.'), 100.0 * f);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (enabled_ && drawn_) fmt::print(stderr, "\n");
  drawn_ = false;
}

}  // namespace blaberus
