#pragma once
// Internal to record/: an InputError carrying one located diagnostic. Built out of line and
// field by field, because GCC 12 at -O2 warns (falsely, -Wmaybe-uninitialized) wherever a
// brace-initialised std::vector<Diagnostic> is inlined.
#include <string>

#include "common/errors.h"

namespace blaberus::record {

// line == 0 means "the file as a whole" (SourceLoc's rule).
InputError input_error_at(const std::string& file, int line, int column, const std::string& key,
                          const std::string& message, const std::string& hint = {});

}  // namespace blaberus::record
