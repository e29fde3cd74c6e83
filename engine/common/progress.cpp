#include "common/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

namespace blaberus {

Progress::Progress(Mode mode, std::chrono::duration<double> log_every, std::FILE* out)
    : mode_(mode == Mode::Auto ? (stderr_is_terminal() ? Mode::Terminal : Mode::Log) : mode), log_every_(log_every), out_(out) {}

bool Progress::stderr_is_terminal() { return isatty(fileno(stderr)) == 1; }

std::string Progress::duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) return fmt::format("{:.1f} s", s);
  const auto whole = static_cast<long long>(std::llround(s));
  if (whole < 3600) return fmt::format("{} min {:02} s", whole / 60, whole % 60);
  return fmt::format("{} h {:02} min", whole / 3600, (whole % 3600) / 60);
}

void Progress::update(const std::string& label, std::size_t done, std::size_t total, const std::string& unit) {
  if (mode_ == Mode::Off || total == 0) return;
  const auto now = Clock::now();
  if (label != label_) {
    if (drawn_) finish();
    label_ = label;
    start_ = last_ = now;
  }
  unit_ = unit;
  done_ = std::min(done, total);
  total_ = total;
  // A terminal is redrawn at most ~20 times a second; a log gets a line every log_every_.
  const auto gap = mode_ == Mode::Terminal ? std::chrono::duration<double>(0.05) : log_every_;
  if (now - last_ < gap) return;
  last_ = now;
  draw(false);
}

void Progress::draw(bool final) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const double f = static_cast<double>(done_) / static_cast<double>(total_);
  const std::string eta = done_ > 0 && done_ < total_ ? ", ETA " + duration_text(elapsed * (1 - f) / f) : "";
  const std::string counts = fmt::format("{}/{}{} ({:.1f} %), {} elapsed{}", done_, total_, unit_.empty() ? "" : " " + unit_, 100.0 * f, duration_text(elapsed), eta);
  if (mode_ == Mode::Terminal) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(f * kWidth);
    // \033[K clears what a longer earlier line left on the right.
    fmt::print(out_, "\r{:<24} [{}{}] {}\033[K", label_.substr(0, 24), std::string(static_cast<std::size_t>(filled), '#'),
               std::string(static_cast<std::size_t>(kWidth - filled), '.'), counts);
  } else {
    fmt::print(out_, "progress: {}: {}{}\n", label_, final ? "finished at " : "", counts);
  }
  std::fflush(out_);
  drawn_ = true;
}

void Progress::finish() {
  if (mode_ != Mode::Off && drawn_ && total_ > 0) {
    draw(true);
    if (mode_ == Mode::Terminal) fmt::print(out_, "\n");
    std::fflush(out_);
  }
  drawn_ = false;
  label_.clear();
}

}  // namespace blaberus
