#include "common/errors.h"

#include <fmt/format.h>

namespace blaberus {

std::string SourceLoc::str() const {
  if (file.empty()) return "<command line>";
  if (line <= 0) return file;
  return fmt::format("{}:{}:{}", file, line, column);
}

std::string Diagnostic::str() const {
  std::string s = loc.str() + ": error: ";
  if (!key_path.empty()) s += "'" + key_path + "': ";
  s += message;
  if (!hint.empty()) s += " (" + hint + ")";
  return s;
}

static std::string join(const std::vector<Diagnostic>& d) {
  std::string s;
  for (const auto& x : d) {
    if (!s.empty()) s += "\n";
    s += x.str();
  }
  return s;
}

// The same problem found twice (a leg type checked for both its legs) is said once.
static std::vector<Diagnostic> distinct(std::vector<Diagnostic> diags) {
  std::vector<Diagnostic> out;
  for (auto& d : diags) {
    const std::string text = d.str();
    bool seen = false;
    for (const auto& o : out) seen = seen || o.str() == text;
    if (!seen) out.push_back(std::move(d));
  }
  return out;
}

InputError::InputError(std::vector<Diagnostic> diags) : InputError(distinct(std::move(diags)), 0) {}

InputError::InputError(std::vector<Diagnostic> diags, int) : std::runtime_error(join(diags)), diags_(std::move(diags)) {}

// Built field by field and out of line: brace-initialising a vector<Diagnostic> in every caller
// is what makes GCC 12 warn falsely (-Wmaybe-uninitialized) at -O2.
static std::vector<Diagnostic> one(SourceLoc loc, std::string key_path, std::string message, std::string hint) {
  Diagnostic d;
  d.loc = std::move(loc);
  d.key_path = std::move(key_path);
  d.message = std::move(message);
  d.hint = std::move(hint);
  std::vector<Diagnostic> v;
  v.push_back(std::move(d));
  return v;
}

InputError::InputError(SourceLoc loc, std::string key_path, std::string message, std::string hint)
    : InputError(one(std::move(loc), std::move(key_path), std::move(message), std::move(hint))) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), diags_{Diagnostic{{}, "", message, ""}} {}

}  // namespace blaberus
