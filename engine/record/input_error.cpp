#include "record/input_error.h"

#include <vector>

namespace blaberus::record {

InputError input_error_at(const std::string& file, int line, int column, const std::string& key,
                          const std::string& message, const std::string& hint) {
  Diagnostic d;
  d.loc.file = file;
  d.loc.line = line;
  d.loc.column = column;
  d.key_path = key;
  d.message = message;
  d.hint = hint;
  std::vector<Diagnostic> diags;
  diags.push_back(std::move(d));
  return InputError(std::move(diags));
}

}  // namespace blaberus::record
