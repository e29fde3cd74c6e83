#include "record/event_log.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/errors.h"
#include "common/errors.h"

namespace blaberus::record {

EventLog::EventLog(std::filesystem::path path) : path_(std::move(path)), out_(path_) {}

void EventLog::append(double t, std::string_view kind, const nlohmann::ordered_json& fields) {
  if (!std::isfinite(t)) throw std::invalid_argument(fmt::format("event '{}' at non-finite time", kind));
  if (kind.empty()) throw std::invalid_argument("event without a kind");
  if (!fields.is_null() && !fields.is_object())
    throw std::invalid_argument(fmt::format("event '{}': fields must be a JSON object", kind));
  nlohmann::ordered_json line;  // ordered so every line starts with t and kind
  line["t"] = t;
  line["kind"] = kind;
  if (fields.is_object()) {
    for (const auto& [key, value] : fields.items()) {
      if (key == "t" || key == "kind")
        throw std::invalid_argument(fmt::format("event '{}': field '{}' is reserved", kind, key));
      line[key] = value;
    }
  }
  const std::string text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  std::lock_guard lock(mutex_);
  if (closed_) throw std::logic_error("EventLog::append after close()");
  out_.stream() << text;
  out_.stream().flush();
  if (!out_.stream()) throw RunError("cannot write " + out_.partial_path().string());
  ++count_;
}

void EventLog::close() {
  std::lock_guard lock(mutex_);
  if (closed_) return;
  out_.commit();
  closed_ = true;
}

std::size_t EventLog::size() const {
  std::lock_guard lock(mutex_);
  return count_;
}

std::vector<nlohmann::ordered_json> read_events(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot open event log '{}'", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const bool partial = path.extension() == ".partial";

  std::vector<nlohmann::ordered_json> events;
  std::size_t start = 0;
  for (int line_no = 1; start < text.size(); ++line_no) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos && partial) break;  // cut off mid-line by a dying process
    std::string_view line(text.data() + start, (nl == std::string::npos ? text.size() : nl) - start);
    start = nl == std::string::npos ? text.size() : nl + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string file = path.string();
    if (line.empty()) throw InputError(SourceLoc{file, line_no, 1}, "", "empty line in an event log");
    auto event = nlohmann::ordered_json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (event.is_discarded())
      throw InputError(SourceLoc{file, line_no, 1}, "", "not a JSON object", "each line holds one {\"t\":..., \"kind\":...}");
    if (!event.is_object() || !event.contains("t") || !event["t"].is_number() || !event.contains("kind") ||
        !event["kind"].is_string())
      throw InputError(SourceLoc{file, line_no, 1}, "", "an event needs a number \"t\" and a string \"kind\"");
    events.push_back(std::move(event));
  }
  return events;
}

}  // namespace blaberus::record
