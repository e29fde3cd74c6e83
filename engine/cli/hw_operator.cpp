#include "cli/hw_operator.h"

#include <fmt/format.h>
#include <poll.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "common/errors.h"

namespace blaberus::cli {

void require_terminal(bool allowed, const std::string& tool, const std::string& flag) {
  if (allowed || isatty(STDIN_FILENO)) return;
  throw InputError(SourceLoc{"<stdin>"}, "", fmt::format("{} moves the robot and asks the operator what it did: stdin is not a terminal", tool),
                   fmt::format("run it from a terminal, or give {} when a script answers for someone watching the robot", flag));
}

std::optional<std::string> Operator::ask(const std::string& prompt, std::span<const double> duties) {
  fmt::print("{}", prompt);
  std::fflush(stdout);
  while (true) {
    if (const auto nl = buffer_.find('\n'); nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      const auto b = line.find_first_not_of(" \t\r");
      const auto e = line.find_last_not_of(" \t\r");
      std::string reply = b == std::string::npos ? std::string() : line.substr(b, e - b + 1);
      if (!isatty(STDIN_FILENO)) fmt::print("{}\n", reply);  // a terminal echoes it; a script's answer is shown the same way
      return reply;
    }
    if (eof_) return std::nullopt;
    // Whatever stdin has now, without waiting: the loop must keep its period.
    pollfd p{STDIN_FILENO, POLLIN, 0};
    if (poll(&p, 1, 0) > 0 && (p.revents & (POLLIN | POLLHUP))) {
      char buf[256];
      const ssize_t n = read(STDIN_FILENO, buf, sizeof buf);
      if (n <= 0) eof_ = true;
      else buffer_.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (!session_.cycle(duties)) return std::nullopt;
  }
}

std::optional<std::optional<double>> Operator::ask_number(const std::string& prompt, std::span<const double> duties) {
  while (true) {
    const auto reply = ask(prompt, duties);
    if (!reply || *reply == "q") return std::nullopt;
    if (*reply == "s") return std::optional<double>{};
    try {
      std::size_t used = 0;
      const double v = std::stod(*reply, &used);
      if (used == reply->size() && std::isfinite(v)) return std::optional<double>{v};
    } catch (const std::exception&) {
    }
    fmt::print("  '{}' is not a number (s skips this point, q quits)\n", *reply);
  }
}

bool mean_readings(assemble::HardwareSession& session, double seconds, std::span<const double> duties, MeanReadings& out) {
  const auto& plant = session.plant();
  out.counts.assign(static_cast<std::size_t>(plant.channel_map().inputs), 0.0);
  out.angles.assign(static_cast<std::size_t>(plant.layout().joint_count()), 0.0);
  out.pressures.assign(static_cast<std::size_t>(2 * plant.layout().joint_count()), 0.0);
  const auto n = std::max(1L, std::lround(seconds / session.period()));
  for (long i = 0; i < n; ++i) {
    if (!session.cycle(duties)) return false;
    const auto c = plant.counts();
    for (std::size_t k = 0; k < out.counts.size(); ++k) out.counts[k] += c[k];
    for (std::size_t k = 0; k < out.angles.size(); ++k) out.angles[k] += plant.angles()[k];
    for (std::size_t k = 0; k < out.pressures.size(); ++k) out.pressures[k] += plant.line_pressures()[k];
  }
  for (auto* v : {&out.counts, &out.angles, &out.pressures})
    for (auto& x : *v) x /= static_cast<double>(n);
  return true;
}

}  // namespace blaberus::cli
