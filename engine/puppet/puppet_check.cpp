#include "puppet/puppet_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace blaberus::puppet {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double deg(double rad) { return rad / kDeg; }

SourceLoc cell_of(const PuppetFile& p, std::size_t row, std::size_t joint) {
  const std::string f = p.file.empty() ? std::string("<puppet>") : p.file.string();
  return SourceLoc{f, p.line(row), p.column(row, joint)};
}

std::string at_row(const PuppetFile& p, std::size_t row) { return fmt::format("row {} (t = {:.3f} s)", row + 1, p.time(row)); }

}  // namespace

bool PuppetCheck::ok() const {
  return std::all_of(joints.begin(), joints.end(), [](const JointCheck& j) { return j.ok(); });
}

PuppetCheck check_puppet(const PuppetFile& p, const model::Model& model, const CheckLimits& limits) {
  PuppetCheck c;
  c.limits = limits;
  c.rom_set = model.rom_set;
  for (const auto& leg : model.legs)
    for (int j = 0; j < leg.dof(); ++j) {
      JointCheck jc;
      jc.joint = static_cast<std::size_t>(leg.first_joint + j);
      jc.rom_min = leg.rom[static_cast<std::size_t>(j)].min;
      jc.rom_max = leg.rom[static_cast<std::size_t>(j)].max;
      c.joints.push_back(jc);
    }
  const std::size_t n = p.rows();
  // The limit is on the step between rows: a little under it for rounding in the file's digits.
  const double max_step = limits.max_joint_speed / p.rate * (1 + 1e-9);
  for (auto& jc : c.joints) {
    const std::size_t j = jc.joint;
    jc.min = jc.max = p.row(0)[j];
    for (std::size_t r = 0; r < n; ++r) {
      const double q = p.row(r)[j];
      jc.min = std::min(jc.min, q);
      jc.max = std::max(jc.max, q);
      if (q < jc.rom_min - limits.rom_margin || q > jc.rom_max + limits.rom_margin) {
        if (jc.rows_out++ == 0) jc.first_out = r;
      }
      if (r == 0) continue;
      const double step = std::abs(q - p.row(r - 1)[j]);
      if (step * p.rate > jc.peak_speed) {
        jc.peak_speed = step * p.rate;
        jc.peak_row = r;
      }
      if (step > max_step && jc.steps_fast++ == 0) jc.first_fast = r;
    }
  }
  return c;
}

std::vector<Diagnostic> check_diagnostics(const PuppetFile& p, const PuppetCheck& c, const std::string& key) {
  std::vector<Diagnostic> d;
  const double margin = deg(c.limits.rom_margin);
  for (const auto& jc : c.joints) {
    const std::string& name = p.joints[jc.joint];
    if (jc.rows_out) {
      const double q = p.row(jc.first_out)[jc.joint];
      const bool low = q < jc.rom_min - c.limits.rom_margin;
      d.push_back({cell_of(p, jc.first_out, jc.joint), "",
                   fmt::format("{} at {} is {:.2f} deg, {} its ROM ({} set, {:.2f}..{:.2f} deg) by more than the margin {:g} deg; {} of {} rows beyond it",
                               name, at_row(p, jc.first_out), deg(q), low ? "below" : "above", c.rom_set, deg(jc.rom_min), deg(jc.rom_max),
                               margin, jc.rows_out, p.rows()),
                   fmt::format("a file made within this robot's ROM (gait.rom names the set), or a wider {}.rom_margin", key)});
    }
    if (jc.steps_fast) {
      const std::size_t r = jc.first_fast;
      const double step = std::abs(p.row(r)[jc.joint] - p.row(r - 1)[jc.joint]);
      d.push_back({cell_of(p, r, jc.joint), "",
                   fmt::format("{} at {} steps {:.2f} deg from the row before: {:.1f} deg/s at {} Hz, above the limit {:.1f} deg/s; {} step{} too fast, "
                               "the fastest {:.1f} deg/s at {}",
                               name, at_row(p, r), deg(step), deg(step * p.rate), p.rate, deg(c.limits.max_joint_speed), jc.steps_fast,
                               jc.steps_fast == 1 ? "" : "s", deg(jc.peak_speed), at_row(p, jc.peak_row)),
                   fmt::format("a slower motion, more rows between the two poses, or a higher {}.max_joint_speed", key)});
    }
  }
  return d;
}

std::string check_report(const PuppetFile& p, const PuppetCheck& c) {
  std::string s = fmt::format("{}: {} rows at {} Hz ({:.3f} s){}{}\n", p.file.string(), p.rows(), p.rate, p.duration(),
                              p.robot.empty() ? "" : ", robot " + p.robot, p.source.empty() ? "" : ", from " + p.source);
  s += fmt::format("limits: the {} ROM + {:g} deg, {:g} deg/s\n", c.rom_set, deg(c.limits.rom_margin), deg(c.limits.max_joint_speed));
  s += fmt::format("{:<10} {:>9} {:>9} {:>9} {:>9} {:>12}  {}\n", "joint", "min deg", "max deg", "rom min", "rom max", "peak deg/s", "check");
  std::size_t bad = 0;
  for (const auto& jc : c.joints) {
    std::string verdict = "ok";
    if (!jc.ok()) {
      ++bad;
      verdict.clear();
      if (jc.rows_out) verdict = fmt::format("out of ROM from {}", at_row(p, jc.first_out));
      if (jc.steps_fast) verdict += fmt::format("{}too fast from {}", verdict.empty() ? "" : "; ", at_row(p, jc.first_fast));
    }
    s += fmt::format("{:<10} {:>9.2f} {:>9.2f} {:>9.2f} {:>9.2f} {:>12.1f}  {}\n", p.joints[jc.joint], deg(jc.min), deg(jc.max), deg(jc.rom_min),
                     deg(jc.rom_max), deg(jc.peak_speed), verdict);
  }
  s += bad ? fmt::format("FAIL: {} of {} joints\n", bad, c.joints.size()) : fmt::format("ok: every joint inside its ROM and speed limit\n");
  return s;
}

}  // namespace blaberus::puppet
