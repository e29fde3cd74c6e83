#pragma once
// Unit-aware arithmetic in scalar values: "${stride} / 2", "(${l1} + 0.5 in) * 2".
// A scalar counts as an expression when it holds a ${...} reference, or starts like a number
// (digit, sign, '.', '(') and has an operator with spaces around it (" + ", " - ", " * ", " / ")
// or starts with '('. "1e-6", "-35 deg" and free text do not.
#include <functional>
#include <string>
#include <string_view>

#include "dsl/units.h"

namespace blaberus::dsl {

bool looks_like_expression(std::string_view text);

// Evaluates `text`. `lookup(name)` returns the value of ${name} (and may throw). Throws
// std::invalid_argument describing the first problem (unknown unit, adding a length to an
// angle, dividing by zero, trailing text, ...).
Quantity evaluate_expression(std::string_view text, const std::function<Quantity(const std::string&)>& lookup);

// The name inside a scalar that is exactly one reference ("${name}"), or "" otherwise.
std::string sole_reference(std::string_view text);

}  // namespace blaberus::dsl
