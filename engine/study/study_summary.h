#pragma once
// What a study leaves beside its variants: summary.csv (one row per variant: index, id, the swept
// values, status, exit status, the chosen metrics with their units, the message of a failure),
// summary.md (also as report.md, what every output folder offers first), a figure per metric
// (study/study_figures.h: against the first swept key or against categories), and contact_sheet.png of each
// variant's first snapshot when the base task renders. Nothing in these files depends on where
// the study folder is or on which machine or shard ran a variant, so a merged study's summary
// equals the unsharded one's.
#include <vector>

#include "study/study_plan.h"
#include "study/variant_process.h"

namespace blaberus::study {

struct SummaryCounts {
  int variants = 0, complete = 0, failed = 0, interrupted = 0, missing = 0;
};

// `indices`: the variants this folder is responsible for (a shard's, or all).
SummaryCounts write_summary(const StudyPlan& plan, const StudyLayout& layout, const std::vector<int>& indices);

}  // namespace blaberus::study
