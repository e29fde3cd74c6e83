#include "assemble/puppet_record.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "record/signal_table.h"

namespace blaberus::assemble {
namespace {

// The run's own description from its manifest (robot, scenario, backend, status), when it has one.
struct RunFacts {
  std::string robot, scenario, backend, status;
};

RunFacts run_facts(const std::filesystem::path& manifest) {
  RunFacts f;
  std::ifstream in(manifest);
  if (!in) return f;
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object()) return f;
  f.status = j.value("status", "");
  if (const auto s = j.find("scenario"); s != j.end() && s->is_object()) {
    f.scenario = s->value("name", "");
    f.backend = s->value("backend", "");
    if (const auto r = s->find("robot"); r != s->end() && r->is_object()) f.robot = r->value("name", "");
  }
  return f;
}

// The value at time t between logged rows k and k + 1 (t within them).
double between(const std::vector<double>& time, const std::vector<double>& v, std::size_t k, double t) {
  if (k + 1 >= time.size()) return v.back();
  const double u = (t - time[k]) / (time[k + 1] - time[k]);
  return v[k] + std::clamp(u, 0.0, 1.0) * (v[k + 1] - v[k]);
}

}  // namespace

RecordedPuppet record_puppet(const std::filesystem::path& run, double rate) {
  const auto table = record::SignalTable::read(run);
  const std::string src = table.source().string();
  const auto targets = table.match("joint.*.*.q_des");
  if (targets.empty())
    throw InputError(SourceLoc{src, 0, 0}, "", "the run recorded no joint targets (joint.<LEG>.<joint>.q_des)", "the folder of a walking or gait run");
  const auto& time = table.time();
  if (table.rows() < 2) throw InputError(SourceLoc{src, 0, 0}, "", fmt::format("{} logged rows: a puppet file needs at least two", table.rows()), "");
  RecordedPuppet out;
  const double span = time.back() - time.front();
  out.log_rate = static_cast<double>(table.rows() - 1) / span;
  // Logged rows are whole control ticks apart: the rate rounds to the microhertz.
  out.log_rate = std::round(out.log_rate * 1e6) / 1e6;
  if (rate <= 0) rate = out.log_rate;
  if (rate > out.log_rate * (1 + 1e-9))
    throw InputError(SourceLoc{"--rate", 0, 0}, "--rate", fmt::format("{:g} Hz is above the run's log rate {:g} Hz", rate, out.log_rate),
                     "a finer file needs a run logged faster (gait.log_rate)");

  puppet::PuppetFile& p = out.file;
  p.rate = rate;
  std::vector<std::string> stance_signals;
  for (const auto* c : targets) {
    const std::string joint = c->name.substr(6, c->name.size() - 6 - 6);  // "joint." ... ".q_des"
    for (std::size_t k = 0; k < c->present.size(); ++k)
      if (!c->present[k] || !std::isfinite(c->values[k]))
        throw InputError(SourceLoc{src, 0, 0}, c->name, fmt::format("no target at t = {:g} s (row {})", time[k], k + 1), "a run whose targets are logged in every row");
    p.joints.push_back(joint);
    const std::string leg = joint.substr(0, joint.find('.'));
    if (p.legs.empty() || p.legs.back() != leg) p.legs.push_back(leg);
  }
  std::vector<const record::SignalColumn*> stance;  // per leg; null when not in every row
  for (const auto& leg : p.legs) {
    const auto* s = table.find("leg." + leg + ".stance");
    if (s && !std::all_of(s->present.begin(), s->present.end(), [](bool b) { return b; })) s = nullptr;
    stance.push_back(s);
    p.has_stance.push_back(s != nullptr);
  }
  const auto n = static_cast<std::size_t>(std::floor(span * rate + 1e-6)) + 1;
  std::size_t k = 0;
  for (std::size_t r = 0; r < n; ++r) {
    const double t = time.front() + static_cast<double>(r) / rate;
    while (k + 1 < time.size() && time[k + 1] <= t + 1e-9) ++k;
    for (const auto* c : targets) p.q.push_back(between(time, c->values, k, t));
    for (std::size_t l = 0; l < p.legs.size(); ++l)
      p.stance.push_back(!stance[l] || stance[l]->values[k] > 0.5 ? 1 : 0);
  }

  const auto dir = std::filesystem::is_directory(run) ? run : table.source().parent_path();
  const RunFacts facts = run_facts(dir / "manifest.json");
  out.status = facts.status;
  p.robot = facts.robot;
  p.source = "recorded from " + dir.string();
  if (!facts.scenario.empty()) p.source += fmt::format(" (scenario {}, backend {}{})", facts.scenario, facts.backend, rate < out.log_rate ? fmt::format(", resampled from {:g} Hz", out.log_rate) : "");
  return out;
}

}  // namespace blaberus::assemble
