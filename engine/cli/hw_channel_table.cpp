#include "cli/hw_channel_table.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace blaberus::cli {
namespace {

constexpr double kPsi = 6894.757293168361;
constexpr double kDeg = 180.0 / std::numbers::pi;

std::string channel_flags(std::uint8_t f) {
  std::string s;
  if (f & hardware::kSaturated) s += "saturated";
  if (f & hardware::kStuck) s += std::string(s.empty() ? "" : ",") + "stuck";
  return s;
}

}  // namespace

ChannelFindings::ChannelFindings(const hardware::HardwarePlant& p)
    : flags(static_cast<std::size_t>(p.channel_map().inputs), 0), disagree(p.channel_map().joints.size(), 0) {}

void ChannelFindings::add_scan(const hardware::HardwarePlant& p) {
  const auto& f = p.monitor().flags();
  for (std::size_t c = 0; c < flags.size() && c < f.size(); ++c) flags[c] |= f[c];
  const auto& d = p.monitor().disagree();
  for (std::size_t j = 0; j < disagree.size() && j < d.size(); ++j) disagree[j] += d[j];
  ++scans;
}

std::vector<std::string> ChannelFindings::problems(const hardware::HardwarePlant& p) const {
  std::vector<std::string> out;
  const auto& map = p.channel_map();
  for (std::size_t c = 0; c < flags.size(); ++c)
    if (flags[c]) out.push_back(fmt::format("{} (input {}) {}", map.input[c].name, c, channel_flags(flags[c])));
  for (std::size_t j = 0; j < disagree.size(); ++j)
    if (disagrees(static_cast<int>(j)))
      out.push_back(fmt::format("{}: its two angle sensors disagree by more than hardware.fusion.disagreement in {} of {} scans", p.layout().joint_name(static_cast<int>(j)),
                                disagree[j], scans));
  return out;
}

std::string channel_table(const hardware::HardwarePlant& p, std::span<const double> counts, const ChannelFindings& findings, ChannelTableOptions o) {
  const auto& map = p.channel_map();
  const auto& cal = p.calibration();
  const auto& lay = p.layout();
  const auto& guard = p.options().guard;
  std::string out = fmt::format("{:<10} {:>15} {:>15} {:>8} {:>16} {:>16} {:>16}", "joint", "angle a deg(cnt)", "angle b deg(cnt)", "fused", "soft limits deg",
                                "flexor psi(cnt)", "extensor psi(cnt)");
  if (o.duties) out += fmt::format(" {:>23}", "duties fi fo ei eo");
  out += "  flags\n";
  const auto sent = p.sent_duties();
  for (int j = 0; j < lay.joint_count(); ++j) {
    const auto& jc = map.joints[static_cast<std::size_t>(j)];
    std::string flags;
    const auto add = [&flags](const std::string& f) { flags += (flags.empty() ? "" : " ") + f; };
    double side[2];
    std::string cells[2];
    for (int s = 0; s < 2; ++s) {
      const int c = jc.angle[static_cast<std::size_t>(s)];
      const double n = counts[static_cast<std::size_t>(c)];
      side[s] = cal.angle(j, s, n);
      cells[s] = fmt::format("{:7.1f}({:5.1f})", side[s] * kDeg, n);
      if (const auto f = findings.flags[static_cast<std::size_t>(c)]) add(fmt::format("{}:{}", s ? "b" : "a", channel_flags(f)));
    }
    const double fused = 0.5 * (side[0] + side[1]);
    if (findings.disagrees(j)) add("sides-disagree");
    std::string limits = "-";
    if (static_cast<std::size_t>(j) < guard.joints.size() && std::isfinite(guard.joints[static_cast<std::size_t>(j)].min)) {
      const auto& lim = guard.joints[static_cast<std::size_t>(j)];
      limits = fmt::format("{:.1f}..{:.1f}", lim.min * kDeg, lim.max * kDeg);
      if (fused < lim.min || fused > lim.max) add("beyond-soft-limit");
    }
    std::string line_cells[2];
    for (int m = 0; m < 2; ++m) {
      const int c = jc.pressure[static_cast<std::size_t>(m)];
      const double n = counts[static_cast<std::size_t>(c)];
      const double abs = cal.pressure(2 * j + m, n);
      line_cells[m] = fmt::format("{:8.1f}({:5.1f})", (abs - cal.atmosphere()) / kPsi, n);
      if (const auto f = findings.flags[static_cast<std::size_t>(c)]) add(fmt::format("{}:{}", m ? "extensor" : "flexor", channel_flags(f)));
      if (guard.max_line_pressure > 0 && abs > guard.max_line_pressure) add(fmt::format("{}:over-max-pressure", m ? "extensor" : "flexor"));
    }
    out += fmt::format("{:<10} {:>15} {:>15} {:8.1f} {:>16} {:>16} {:>16}", lay.joint_name(j), cells[0], cells[1], fused * kDeg, limits, line_cells[0], line_cells[1]);
    if (o.duties) {
      const auto v = static_cast<std::size_t>(j * seam::kValvesPerJoint);
      out += fmt::format("  {:5.2f} {:5.2f} {:5.2f} {:5.2f}", sent[v], sent[v + 1], sent[v + 2], sent[v + 3]);
    }
    out += "  " + (flags.empty() ? std::string("ok") : flags) + "\n";
  }
  return out;
}

}  // namespace blaberus::cli
