#pragma once
// `output.animal_comparison` of a walking run (seed 9.5, table 13, figures 95-107): the run's
// desired and measured joint angles against the animal's walking range and the robot's
// reference ROM, all in one angle convention. Writes animal_range.csv (one row per joint: the
// swept ranges, how far short of the animal's at each end, the share covered), a figure per
// joint (figures/animal_range_<LEG>_<joint>) and one of all joints' ranges side by side
// (figures/animal_range); digitised animal histories, when given, are drawn in the joint figures.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/animal_range.h"
#include "analysis/walking_trace.h"
#include "dsl/scenario.h"
#include "model/model.h"
#include "plot/figure.h"
#include "record/report.h"

namespace blaberus::tasks {

// Everything wrong with the block, as one InputError at its keys (ROM sets the robot file does
// not have, an unknown convention or leg, an animal set without any of the legs' joints), and
// the animal CSV read once so a bad file is refused at its line before a run folder exists.
void validate_animal_comparison(const dsl::LoadedScenario& loaded, const model::Model& model);

struct AnimalComparison {
  std::vector<analysis::AnimalRangeRow> rows;  // in the block's convention, degrees
  nlohmann::json json;                         // for walking_metrics.json's "animal_range"
  std::vector<record::Metric> metrics;         // "joints short of the animal range", per joint "... short of the animal range"
  record::Table table;                         // the report's table
  std::vector<std::filesystem::path> figures;  // relative to the run folder (PNG)
};

// The comparison over the window [t0, t1] of the trace; writes animal_range.csv into `run_dir`
// and the figures into `figures_dir`.
AnimalComparison write_animal_comparison(const dsl::LoadedScenario& loaded, const model::Model& model, const analysis::WalkingTrace& trace,
                                         double t0, double t1, const std::filesystem::path& run_dir,
                                         const std::filesystem::path& figures_dir, const plot::Formats& formats);

}  // namespace blaberus::tasks
