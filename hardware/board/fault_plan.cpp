#include "board/fault_plan.h"

#include <fmt/format.h>

#include <charconv>
#include <map>

#include "common/errors.h"

namespace blaberus::hardware {
namespace {

template <class T>
bool parse(const std::string& s, T& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

[[noreturn]] void bad(const std::string& spec, const std::string& why) {
  throw InputError(SourceLoc{"<command line>"}, "--fault", fmt::format("'{}': {}", spec, why),
                   "KIND@SECONDS[:ARG], e.g. drop@1.0:3, corrupt@1.0:2, reorder@1.0, replay@1.0:5, delay@1.0:0.2, silence@1.0, exit@1.0, stuck@1.0:RF.beta.angle.a=255, estop@1.0");
}

}  // namespace

PlannedFault parse_fault(const std::string& spec, const ChannelMap& map) {
  static const std::map<std::string, FaultType> kinds{{"drop", FaultType::Drop},       {"corrupt", FaultType::Corrupt}, {"reorder", FaultType::Reorder},
                                                      {"replay", FaultType::Replay},   {"delay", FaultType::Delay},     {"silence", FaultType::Silence},
                                                      {"exit", FaultType::Exit},       {"stuck", FaultType::Stuck},     {"estop", FaultType::Estop}};
  PlannedFault f;
  f.text = spec;
  const auto at = spec.find('@');
  if (at == std::string::npos) bad(spec, "no @TIME");
  const auto kind = kinds.find(spec.substr(0, at));
  if (kind == kinds.end()) bad(spec, fmt::format("unknown fault '{}'", spec.substr(0, at)));
  f.type = kind->second;
  const auto colon = spec.find(':', at);
  const std::string time = spec.substr(at + 1, colon == std::string::npos ? std::string::npos : colon - at - 1);
  const std::string arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (!parse(time, f.at) || f.at < 0) bad(spec, fmt::format("'{}' is not a time in seconds >= 0", time));
  switch (f.type) {
    case FaultType::Drop:
    case FaultType::Corrupt:
    case FaultType::Replay:
      if (arg.empty()) f.count = 1;
      else if (!parse(arg, f.count) || f.count < 1) bad(spec, fmt::format("'{}' is not a frame count >= 1", arg));
      break;
    case FaultType::Delay:
      if (!parse(arg, f.delay) || f.delay <= 0) bad(spec, "delay needs :SECONDS > 0");
      break;
    case FaultType::Stuck: {
      const auto eq = arg.find('=');
      if (eq == std::string::npos) bad(spec, "stuck needs :CHANNEL=COUNT");
      f.channel = map.find_input(arg.substr(0, eq));
      if (f.channel < 0) bad(spec, fmt::format("'{}' is not an input channel of {}", arg.substr(0, eq), map.file.filename().string()));
      if (!parse(arg.substr(eq + 1), f.value) || f.value < 0 || f.value > 65535) bad(spec, "the count is not 0..65535");
      break;
    }
    default:
      if (!arg.empty()) bad(spec, "this fault takes no argument");
  }
  return f;
}

}  // namespace blaberus::hardware
