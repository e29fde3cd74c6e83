#pragma once
// A study's figure of one metric. When the first swept key is numeric (and study.figures.x is not
// set): the metric against it, one line per combination of the other keys. Otherwise categories:
// the combinations of the study.figures.x keys' values (or of the first key's) side by side as
// named ticks, one marker series per combination of the other keys, nudged apart so none hides
// another. Variants that did not complete are drawn as black "failed" points, not dropped; a
// complete variant without the metric is left out.
#include <optional>
#include <string>
#include <vector>

#include "plot/figure.h"
#include "study/study_plan.h"
#include "study/variant_process.h"

namespace blaberus::study {

struct SummaryRow {
  const Variant* v = nullptr;
  VariantOutcome outcome;
  std::vector<std::optional<double>> values;  // per chosen metric
};

plot::Figure metric_figure(const StudyPlan& plan, const std::vector<SummaryRow>& rows, std::size_t metric, const std::string& unit);

}  // namespace blaberus::study
