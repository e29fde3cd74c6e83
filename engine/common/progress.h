#pragma once
// Progress of long tasks on stderr. On a terminal: a bar redrawn in place with done/total, the
// elapsed time and an ETA. Otherwise (a log file, a pipe, a batch job): a plain line every few
// seconds of wall time, so the log shows the job is alive and how far it is, and a closing line
// for each step that printed any. Off: nothing (`run --quiet`).
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace blaberus {

class Progress {
 public:
  enum class Mode { Auto, Terminal, Log, Off };
  using Clock = std::chrono::steady_clock;

  // Auto: Terminal when stderr is a terminal, else Log. `out` is where it writes (stderr).
  explicit Progress(Mode mode = Mode::Auto, std::chrono::duration<double> log_every = std::chrono::seconds(5), std::FILE* out = stderr);

  // `label` names the step; a new label starts a new step (its clock and ETA restart).
  // `unit` follows the counts ("ms simulated"); empty for plain counts.
  void update(const std::string& label, std::size_t done, std::size_t total, const std::string& unit = {});
  // Ends the step: the bar's final state and a newline, or the log's closing line.
  void finish();

  Mode mode() const { return mode_; }
  static bool stderr_is_terminal();
  // "1 h 02 min", "3 min 20 s", "12.3 s"
  static std::string duration_text(double seconds);

 private:
  void draw(bool final);

  Mode mode_;
  std::chrono::duration<double> log_every_;
  std::FILE* out_;
  std::string label_, unit_;
  std::size_t done_ = 0, total_ = 0;
  bool drawn_ = false;
  Clock::time_point start_{}, last_{};
};

}  // namespace blaberus
