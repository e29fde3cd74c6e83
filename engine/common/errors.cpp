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

InputError::InputError(std::vector<Diagnostic> diags)
    : std::runtime_error(join(diags)), diags_(std::move(diags)) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), diags_{Diagnostic{{}, "", message, ""}} {}

}  // namespace blaberus
