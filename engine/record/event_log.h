#pragma once
// events.jsonl: discrete events of a run (contacts, faults, phase switches), one JSON object per
// line, {"t": <seconds>, "kind": "...", ...fields}. Events are rare next to signal rows, so they
// are written synchronously and flushed per line: after a crash the .partial still holds every
// event up to the end. Written as "<path>.partial", renamed on close().
#include <cstddef>
#include <filesystem>
#include <mutex>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"

namespace blaberus::record {

class EventLog {
 public:
  explicit EventLog(std::filesystem::path path);  // creates "<path>.partial" now
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;

  // `fields` is an object (or null for none) and must not hold "t" or "kind". `t` must be
  // finite. Thread-safe: a fault may be reported from another thread than the control loop.
  // Fields keep the order given (ordered_json; a plain json converts, with its keys sorted).
  void append(double t, std::string_view kind, const nlohmann::ordered_json& fields = nullptr);
  void close();  // renames to the final name; idempotent

  std::size_t size() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  mutable std::mutex mutex_;
  AtomicOutput out_;
  std::size_t count_ = 0;
  bool closed_ = false;
};

// Reads an events.jsonl (or its .partial) back, one object per line in file order. A malformed
// line throws InputError naming the file and line; a truncated last line of a .partial (the
// process died mid-write) is ignored.
std::vector<nlohmann::ordered_json> read_events(const std::filesystem::path& path);

}  // namespace blaberus::record
