// Study files expand to the variants they say: grids, zips, keys set together, seeded random
// samples; ids from values only; refusals at the study file's line and column.
#include <gtest/gtest.h>

#include <fstream>

#include "common/errors.h"
#include "study/study_figures.h"
#include "study/study_plan.h"
#include "test_support.h"

namespace blaberus {
namespace {

namespace fs = std::filesystem;

fs::path write_study(const std::string& name, const std::string& study_block, const std::string& top = "seed: 5\n") {
  const fs::path dir = fs::temp_directory_path() / "blaberus-study-plan-test";
  fs::create_directories(dir);
  const fs::path f = dir / (name + ".yaml");
  std::ofstream(f) << "schema_version: 1\nname: " << name << "\ntask: study\n" << top << "study:\n  base: "
                   << (test::source_dir() / "scenarios/air_walking_tripod.yaml").string() << "\n" << study_block;
  return f;
}

std::string value_of(const study::Variant& v, const std::string& key) {
  for (const auto& s : v.settings)
    if (s.key == key) return s.value;
  return "<unset>";
}

TEST(StudyPlan, AGridRunsEveryCombinationWithTheLastAxisFastest) {
  const auto plan = study::load_study(write_study("grid", "  vary:\n"
                                                          "    - {key: joint_control.gains.kp, values: [4 rad^-1, 6 rad^-1]}\n"
                                                          "    - {key: joint_control.gains.kd, range: {from: 0.1 s/rad, to: 0.3 s/rad, step: 0.1 s/rad}}\n"));
  ASSERT_EQ(plan.variants.size(), 6u);
  EXPECT_EQ(value_of(plan.variants[0], "joint_control.gains.kp"), "4 rad^-1");
  EXPECT_EQ(value_of(plan.variants[0], "joint_control.gains.kd"), "0.1 s/rad");
  EXPECT_EQ(value_of(plan.variants[1], "joint_control.gains.kd"), "0.2 s/rad");
  EXPECT_EQ(value_of(plan.variants[2], "joint_control.gains.kd"), "0.3 s/rad");  // `to` is included
  EXPECT_EQ(value_of(plan.variants[3], "joint_control.gains.kp"), "6 rad^-1");
  EXPECT_EQ(plan.swept_keys, (std::vector<std::string>{"joint_control.gains.kp", "joint_control.gains.kd"}));
}

TEST(StudyPlan, CommandLineSetAndVariantsNarrowAStudyAndChangeItsFingerprint) {
  const auto file = write_study("tweaks", "  set: {walking.duration: 4 s}\n  vary:\n"
                                          "    - {key: joint_control.gains.kp, values: [4 rad^-1, 6 rad^-1, 8 rad^-1]}\n");
  const auto full = study::load_study(file);
  study::StudyTweaks t;
  t.set.push_back(dsl::parse_override("walking.duration=1s"));
  t.only = {2, 0};
  const auto narrow = study::load_study(file, t);
  ASSERT_EQ(narrow.variants.size(), 2u);
  EXPECT_EQ(narrow.variants[0].index, 0);  // renumbered in the order given
  EXPECT_EQ(narrow.variants[0].id, full.variants[2].id);  // the same values, the same id
  EXPECT_EQ(narrow.variants[1].id, full.variants[0].id);
  ASSERT_EQ(narrow.common.size(), 2u);  // after the study's own set: the command line wins
  EXPECT_EQ(narrow.common.back().key, "walking.duration");
  EXPECT_EQ(narrow.common.back().value, "1s");
  const auto o = study::overrides_of(narrow, narrow.variants[0]);
  EXPECT_EQ(o[1].path, "walking.duration");
  EXPECT_EQ(o[1].value, "1s");
  EXPECT_NE(narrow.fingerprint, full.fingerprint);
  study::StudyTweaks only_set;
  only_set.set = t.set;
  EXPECT_NE(study::load_study(file, only_set).fingerprint, full.fingerprint);
  study::StudyTweaks out_of_range;
  out_of_range.only = {3};
  try {
    study::load_study(file, out_of_range);
    ADD_FAILURE() << "variant 3 of a 3-variant study was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no variant 3"), std::string::npos) << e.what();
  }
}

TEST(StudyPlan, ZipPairsTheAxesAndKeysSetTogetherMoveTogether) {
  const auto plan = study::load_study(write_study("zip", "  combine: zip\n  vary:\n"
                                                         "    - {keys: [robot.legs.front.coxa_inclination, walking.duration], values: [[0 deg, 1 s], [20 deg, 2 s]]}\n"
                                                         "    - {key: joint_control.gains.kp, values: [4 rad^-1, 8 rad^-1]}\n"));
  ASSERT_EQ(plan.variants.size(), 2u);
  EXPECT_EQ(value_of(plan.variants[1], "robot.legs.front.coxa_inclination"), "20 deg");
  EXPECT_EQ(value_of(plan.variants[1], "walking.duration"), "2 s");
  EXPECT_EQ(value_of(plan.variants[1], "joint_control.gains.kp"), "8 rad^-1");
  EXPECT_THROW(study::load_study(write_study("ragged", "  combine: zip\n  vary:\n"
                                                       "    - {key: joint_control.gains.kp, values: [4 rad^-1, 8 rad^-1]}\n"
                                                       "    - {key: joint_control.gains.kd, values: [0.1 s/rad]}\n")),
               InputError);
}

TEST(StudyPlan, RandomSamplesComeFromTheStudySeedAndStayInTheirRange) {
  const std::string block = "  vary:\n    - {random: {samples: 5, keys: {joint_control.gains.kp: {min: 4 rad^-1, max: 8 rad^-1}}}}\n";
  const auto a = study::load_study(write_study("rand_a", block));
  const auto b = study::load_study(write_study("rand_b", block));
  const auto c = study::load_study(write_study("rand_c", block, "seed: 6\n"));
  ASSERT_EQ(a.variants.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(a.variants[i].id, b.variants[i].id);  // same seed, same samples, same ids
    const double kp = std::stod(value_of(a.variants[i], "joint_control.gains.kp"));
    EXPECT_GE(kp, 4.0);
    EXPECT_LT(kp, 8.0);
  }
  EXPECT_NE(value_of(a.variants[0], "joint_control.gains.kp"), value_of(c.variants[0], "joint_control.gains.kp"));
}

TEST(StudyPlan, IdsComeFromValuesAloneAndSeedsFromTheStudySeed) {
  const std::string block = "  vary:\n    - {key: joint_control.gains.kp, values: [4 rad^-1, 6 rad^-1]}\n";
  const auto a = study::load_study(write_study("ids_a", block));
  const auto reordered = study::load_study(write_study("ids_b", "  vary:\n    - {key: joint_control.gains.kp, values: [6 rad^-1, 4 rad^-1]}\n"));
  const auto other_seed = study::load_study(write_study("ids_c", block, "seed: 9\n"));
  EXPECT_EQ(a.variants[0].id, reordered.variants[1].id);
  EXPECT_NE(a.variants[0].id, a.variants[1].id);
  EXPECT_EQ(a.variants[0].id, other_seed.variants[0].id);
  EXPECT_NE(a.variants[0].seed, other_seed.variants[0].seed);
  const auto o = study::overrides_of(a, a.variants[0]);
  ASSERT_FALSE(o.empty());
  EXPECT_EQ(o.back().path, "seed");
}

TEST(StudyPlan, MalformedStudiesAreRefusedWhereTheyWereWritten) {
  const auto expect_at = [](const fs::path& f, int line, const std::string& words) {
    try {
      study::load_study(f);
      ADD_FAILURE() << "accepted " << f;
    } catch (const InputError& e) {
      ASSERT_FALSE(e.diagnostics().empty());
      EXPECT_EQ(e.diagnostics()[0].loc.line, line) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  // Lines: 1 schema_version, 2 name, 3 task, 4 seed, 5 study, 6 base, 7 vary, 8 the first axis.
  expect_at(write_study("empty_range", "  vary:\n    - {key: joint_control.gains.kd, range: {from: 1 s/rad, to: 0.5 s/rad, step: 0.1 s/rad}}\n"), 8, "empty");
  expect_at(write_study("units", "  vary:\n    - {key: joint_control.gains.kd, range: {from: 0.1 s/rad, to: 0.5 rad, step: 0.1 s/rad}}\n"), 8, "units");
  expect_at(write_study("twice", "  vary:\n    - {key: joint_control.gains.kp, values: [4 rad^-1]}\n    - {key: joint_control.gains.kp, values: [6 rad^-1]}\n"), 9, "twice");
  expect_at(write_study("typo", "  vary:\n    - {key: joint_control.gains.kp, valeus: [4 rad^-1]}\n"), 8, "unknown key");
  expect_at(write_study("figure_key", "  vary:\n    - {key: gait.generator, values: [tripod, cruse]}\n  figures: {x: [gait.generatr]}\n"), 9, "not a swept key");
}

// Categories on x: the combinations of the figures.x keys' values as named ticks in grid order,
// one marker series per value of the other key, nudged apart inside a category; a variant that
// failed is a black point at its place, a complete one without the metric is left out.
TEST(StudyFigures, StringFactorsAreNamedCategoriesWithOneSeriesPerOtherValue) {
  const auto plan = study::load_study(write_study("categories", "  vary:\n"
                                                                "    - {key: gait.generator, values: [tripod, cruse]}\n"
                                                                "    - {key: dynamics.terrain.kind, values: [flat, step]}\n"
                                                                "    - {key: joint_control.kind, values: [p, pd]}\n"
                                                                "  metrics: [forward velocity]\n"
                                                                "  figures: {x: [gait.generator, dynamics.terrain.kind]}\n"));
  ASSERT_EQ(plan.figure_x, (std::vector<std::string>{"gait.generator", "dynamics.terrain.kind"}));
  std::vector<study::SummaryRow> rows;
  for (const auto& v : plan.variants) {
    study::SummaryRow r{&v, {}, {static_cast<double>(v.index)}};
    r.outcome.status = v.index == 5 ? "failed" : "complete";
    if (v.index == 6) r.values[0].reset();
    rows.push_back(r);
  }
  const auto f = study::metric_figure(plan, rows, 0, "in/s");
  ASSERT_EQ(f.xtick_labels.size(), 4u);
  EXPECT_EQ(f.xtick_labels[0].second, "tripod, flat");
  EXPECT_EQ(f.xtick_labels[3].second, "cruse, step");
  ASSERT_EQ(f.series.size(), 3u);  // p, pd, failed
  EXPECT_EQ(f.series[0].label, "p");
  EXPECT_EQ(f.series[1].label, "pd");
  EXPECT_EQ(f.series[2].label, "failed");
  EXPECT_EQ(f.series[0].y, (std::vector<double>{0, 2, 4}));  // variant 6 (cruse, step, p) has no value
  EXPECT_EQ(f.series[1].y, (std::vector<double>{1, 3, 7}));  // variant 5 failed
  ASSERT_EQ(f.series[2].x.size(), 1u);
  EXPECT_GT(f.series[2].x[0], 2.0);  // in its category (cruse, flat), right of the centre: pd
  EXPECT_LT(f.series[2].x[0], 2.5);
  EXPECT_LT(f.series[0].x[0], 0.0);  // p left of tripod, flat's tick, pd right of it
  EXPECT_GT(f.series[1].x[0], 0.0);
  EXPECT_EQ(f.ylabel, "forward velocity [in/s]");
  EXPECT_NE(f.xlabel.find("markers: kind"), std::string::npos);
}

TEST(StudyPlan, EveryVariantIsCheckedAtTheStudyFilesLocation) {
  const auto plan = study::load_study(write_study("check", "  vary:\n    - {key: joint_control.gains.kp, values: [4 rad^-1, 4 kg]}\n"));
  try {
    study::validate_variants(plan, [](const dsl::LoadedScenario&) {});
    ADD_FAILURE() << "a value in the wrong unit passed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].loc.file, plan.file.string());
    EXPECT_EQ(e.diagnostics()[0].loc.line, 8);
    EXPECT_NE(e.diagnostics()[0].message.find("variant 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace blaberus
