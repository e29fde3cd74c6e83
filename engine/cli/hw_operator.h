#pragma once
// The operator at the terminal, for the interactive hardware tools (hw valves, hw calibrate):
// prompts on stdout, answers from stdin, one line each. While the operator thinks, the control
// loop goes on (the board's watchdog would trip otherwise, and a joint held at its stop for a
// measurement must stay there). A tool that moves the robot refuses a stdin that is not a
// terminal unless told (--allow-non-terminal), so a pipe or a cron job cannot answer for a person
// who is not there.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "assemble/hardware_session.h"

namespace blaberus::cli {

// InputError (exit 2) naming `flag` when stdin is not a terminal and `allowed` is false.
void require_terminal(bool allowed, const std::string& tool, const std::string& flag);

class Operator {
 public:
  explicit Operator(assemble::HardwareSession& session) : session_(session) {}
  // Prints `prompt`, then cycles the session with `duties` until a line arrives; the line,
  // trimmed, or nullopt at the end of input or when the session ended (fault or signal).
  std::optional<std::string> ask(const std::string& prompt, std::span<const double> duties);
  // A number, re-asking until one is typed; an empty optional inside when the operator typed "s"
  // (skip); nullopt for "q", the end of input or the end of the session.
  std::optional<std::optional<double>> ask_number(const std::string& prompt, std::span<const double> duties);

 private:
  assemble::HardwareSession& session_;
  std::string buffer_;
  bool eof_ = false;
};

// Mean readings over `seconds` of cycles with `duties` (engine valve order); false when the
// session ended (fault or signal).
struct MeanReadings {
  std::vector<double> counts;     // per input channel
  std::vector<double> angles;     // per joint, fused [rad]
  std::vector<double> pressures;  // per line [Pa, absolute]
};
bool mean_readings(assemble::HardwareSession& session, double seconds, std::span<const double> duties, MeanReadings& out);

}  // namespace blaberus::cli
