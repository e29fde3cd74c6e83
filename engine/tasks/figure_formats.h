#pragma once
#include "dsl/scenario.h"
#include "plot/figure.h"

namespace blaberus::tasks {
// The scenario's output.figure_formats as the plot module's format set.
plot::Formats figure_formats(const dsl::OutputConfig& out);
}  // namespace blaberus::tasks
