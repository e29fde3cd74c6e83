#include "record/memory_sink.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "common/errors.h"
#include "record/signal_name.h"

namespace blaberus::record {

MemorySink::MemorySink(std::vector<std::string> keep) : keep_(std::move(keep)) {
  for (const auto& p : keep_)
    if (auto problem = signal_pattern_problem(p); !problem.empty())
      throw InputError(fmt::format("signal pattern '{}' {}", p, problem));
}

void MemorySink::open(const std::vector<SignalInfo>& signals) {
  if (!columns_.empty() || rows_ > 0) throw std::logic_error("MemorySink::open called twice");
  for (std::size_t i = 0; i < signals.size(); ++i) {
    const auto& s = signals[i];
    const bool kept = keep_.empty() || std::any_of(keep_.begin(), keep_.end(), [&](const auto& p) { return glob_match(p, s.name); });
    if (!kept) continue;
    kept_.push_back(i);
    kept_decimation_.push_back(s.decimation);
    by_name_.emplace(s.name, columns_.size());
    columns_.emplace_back();
    times_[s.decimation];  // one time vector per decimation; std::map keeps its address
  }
  for (std::size_t c = 0; c < columns_.size(); ++c) columns_[c].t = &times_.at(kept_decimation_[c]);
  for (const auto& [d, t] : times_) decimations_.push_back(d);
}

void MemorySink::write(const RowView& row) {
  for (const int d : decimations_)
    if (row.tick % d == 0) times_.at(d).push_back(row.time_s);
  for (std::size_t c = 0; c < columns_.size(); ++c)
    if (row.tick % kept_decimation_[c] == 0) columns_[c].v.push_back(row.values[kept_[c]]);
  ++rows_;
}

void MemorySink::reserve(std::size_t rows) {
  for (auto& [d, t] : times_) t.reserve(t.size() + rows / static_cast<std::size_t>(d) + 1);
  for (std::size_t c = 0; c < columns_.size(); ++c)
    columns_[c].v.reserve(columns_[c].v.size() + rows / static_cast<std::size_t>(kept_decimation_[c]) + 1);
}

const MemorySink::Column* MemorySink::find(std::string_view name) const {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &columns_[it->second];
}

std::vector<double> MemorySink::take(std::string_view name) {
  const auto it = by_name_.find(name);
  if (it == by_name_.end()) return {};
  std::vector<double> out = std::move(columns_[it->second].v);
  columns_[it->second].v = {};
  return out;
}

}  // namespace blaberus::record
