#include "record/signal_registry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "common/errors.h"
#include "common/text.h"
#include "record/signal_name.h"

namespace blaberus::record {
namespace {

// Signals come from code and from scenario files alike; the message names the signal either way.
[[noreturn]] void bad_signal(const std::string& name, const std::string& message,
                             const std::string& hint = {}) {
  throw InputError(fmt::format("signal '{}': {}{}", name, message, hint.empty() ? "" : " (" + hint + ")"));
}

}  // namespace

SignalRegistry::~SignalRegistry() = default;  // writers not closed keep their .partial files

SignalId SignalRegistry::add(std::string name, std::string unit, int decimation, std::string description) {
  if (frozen_) throw std::logic_error("SignalRegistry::add('" + name + "') after freeze()");
  if (auto p = signal_name_problem(name); !p.empty())
    bad_signal(name, "signal name " + p, "for example leg.RF.alpha.q");
  if (auto p = unit_problem(unit); !p.empty())
    bad_signal(name, fmt::format("the unit '{}' {}", unit, p));
  if (decimation < 1)
    bad_signal(name, fmt::format("decimation must be at least 1, got {}", decimation));
  if (by_name_.contains(name)) bad_signal(name, "signal registered twice");
  // The name must not be a group of an existing signal, nor have one as a group.
  for (std::size_t dot = name.find('.'); dot != std::string::npos; dot = name.find('.', dot + 1)) {
    const std::string_view prefix(name.data(), dot);
    if (by_name_.contains(prefix))
      bad_signal(name, fmt::format("'{}' is already a signal, so it cannot also be a group", prefix));
  }
  const std::string group = name + ".";
  if (auto it = by_name_.lower_bound(group); it != by_name_.end() && it->first.starts_with(group))
    bad_signal(name, fmt::format("'{}' is already a group (of '{}'), so it cannot also be a signal",
                                 name, it->first));
  if (signals_.size() >= std::numeric_limits<std::uint32_t>::max() - 1)
    throw std::length_error("too many signals");

  const auto index = static_cast<std::uint32_t>(signals_.size());
  by_name_.emplace(name, index);
  signals_.push_back({std::move(name), std::move(unit), decimation, std::move(description)});
  values_.push_back(std::numeric_limits<double>::quiet_NaN());
  return SignalId{index};
}

void SignalRegistry::attach_writer(std::unique_ptr<RowWriter> writer) {
  if (!writer) throw std::invalid_argument("SignalRegistry::attach: null writer");
  if (closed_) throw std::logic_error("SignalRegistry::attach after close()");
  if (frozen_) writer->open(signals_);
  writers_.push_back(std::move(writer));
}

void SignalRegistry::freeze() {
  if (frozen_) return;
  for (const auto& s : signals_) decimations_.push_back(s.decimation);
  std::sort(decimations_.begin(), decimations_.end());
  decimations_.erase(std::unique(decimations_.begin(), decimations_.end()), decimations_.end());
  values_.shrink_to_fit();  // no growth after this point; set() never reallocates
  frozen_ = true;
  for (auto& w : writers_) w->open(signals_);
}

void SignalRegistry::sample(std::int64_t tick, double time_s) {
  if (!frozen_) throw std::logic_error("SignalRegistry::sample before freeze()");
  if (closed_) throw std::logic_error("SignalRegistry::sample after close()");
  if (any_tick_ && tick <= last_tick_)
    throw std::logic_error(fmt::format("SignalRegistry::sample: tick {} after tick {}", tick, last_tick_));
  if (!std::isfinite(time_s) || (any_tick_ && !(time_s > last_time_)))
    throw std::logic_error(fmt::format("SignalRegistry::sample: time {} after time {}", time_s, last_time_));
  any_tick_ = true;
  last_tick_ = tick;
  last_time_ = time_s;
  // Decimations ascend, and 1 (the common case) divides everything: usually one test.
  const bool due = std::any_of(decimations_.begin(), decimations_.end(),
                               [tick](int d) { return tick % d == 0; });
  if (!due) return;
  const RowView row{tick, time_s, values_};
  for (auto& w : writers_) w->write(row);
  ++rows_;
}

void SignalRegistry::close() {
  if (closed_) return;
  closed_ = true;
  std::exception_ptr first;
  for (auto& w : writers_) {
    try {
      w->close();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

std::optional<SignalId> SignalRegistry::find(std::string_view name) const {
  const auto it = by_name_.find(name);
  if (it == by_name_.end()) return std::nullopt;
  return SignalId{it->second};
}

SignalId SignalRegistry::at(std::string_view name) const {
  if (auto id = find(name)) return *id;
  std::vector<std::string> names;
  names.reserve(signals_.size());
  for (const auto& s : signals_) names.push_back(s.name);
  const std::string near = closest_match(name, names);
  bad_signal(std::string(name), "no such signal", near.empty() ? "" : "did you mean '" + near + "'?");
}

std::vector<SignalId> SignalRegistry::match(std::string_view pattern) const {
  if (auto p = signal_pattern_problem(pattern); !p.empty())
    throw InputError(fmt::format("signal pattern '{}' {}", pattern, p));
  std::vector<SignalId> out;
  for (std::uint32_t i = 0; i < signals_.size(); ++i)
    if (glob_match(pattern, signals_[i].name)) out.push_back(SignalId{i});
  return out;
}

}  // namespace blaberus::record
