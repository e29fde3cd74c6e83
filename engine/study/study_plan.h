#pragma once
// A study file (`task: study`) and the variants it expands to. A study names a `base:` scenario
// (any task), `set:` overrides for every variant, and `vary:` axes, each a list of settings
// (one or several key = value pairs set together):
//
//   study:
//     base: ../air_walking_tripod.yaml
//     set: {walking.duration: 2 s}
//     vary:
//       - {key: joint_control.gains.kp, values: [4 rad^-1, 6 rad^-1]}
//       - {key: joint_control.gains.kd, range: {from: 0.1 s/rad, to: 0.3 s/rad, step: 0.1 s/rad}}
//       - {keys: [robot.legs.front.coxa_inclination, robot.rom.design.RF.gamma],
//          values: [[0 deg, [-10 deg, 40 deg]], [20 deg, [0 deg, 50 deg]]]}
//       - {random: {samples: 4, keys: {robot.pneumatics.supply.regulator_pressure_gauge: {min: 60 psi, max: 90 psi}}}}
//     combine: grid            # or zip: the axes side by side, all of one length
//     metrics: [forward velocity, RF mean foot position error]
//     figures: {x: [gait.generator, dynamics.terrain.kind]}   # categories on x, the rest as series
//     max_variants: 100        # more needs --yes
//
// Every variant gets an id from its values alone (the same values, the same id: resuming and
// sharding rely on it) and, unless the study sets `seed` itself, a seed derived from the
// study's seed and that id. Values keep the study file's locations, so a variant whose value
// is wrong is refused at the study file's line and column.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dsl/resolve.h"
#include "dsl/scenario.h"

namespace blaberus::study {

struct Setting {
  std::string key;    // "joint_control.gains.kp"
  std::string value;  // YAML text, as --set takes it: "6 rad^-1", "[0 deg, 50 deg]"
  SourceLoc loc;      // where the study file wrote it
};

struct Variant {
  int index = 0;                  // position in the study (grid order, last axis fastest)
  std::string id;                 // 16 hex digits from the settings
  std::vector<Setting> settings;  // the swept keys' values, in swept_keys order
  std::uint64_t seed = 0;         // the scenario seed this variant runs with
};

struct StudyPlan {
  std::string name, description;
  std::filesystem::path file;   // the study file
  std::filesystem::path base;   // the base scenario, absolute
  std::uint64_t seed = 1;
  bool seed_swept = false;      // a variation or `set` writes `seed`: no derived seed
  std::vector<Setting> common;  // study.set, applied before every variant's own settings
  std::vector<std::string> swept_keys;
  std::vector<std::string> metrics;
  // study.figures.x: the swept keys whose combinations are the figures' x categories (the others
  // become the series); empty: the first swept key on x (as categories when not numeric).
  std::vector<std::string> figure_x;
  int max_variants = 100;
  SourceLoc limit_loc;          // where max_variants (or else vary) was written
  std::vector<Variant> variants;
  std::string fingerprint;      // base and every variant id: which study a folder holds
};

// A value's leading number and the unit written after it ("0.1 s/rad" -> {0.1, "s/rad"}); empty
// when the text does not start with a finite number.
struct NumberAndUnit {
  double value = 0;
  std::string unit;
};
std::optional<NumberAndUnit> split_number_unit(const std::string& text);

// Whether a YAML file is a study (its top-level `task` is `study`). Never throws.
bool is_study_file(const std::filesystem::path& file);

// What `study run` adds to a study from its command line: `--set` overrides applied to every
// variant after study.set (a shorter duration for a quick look), and `--variants` keeping only
// the variants of these indices (renumbered from 0). Both are part of the plan's fingerprint.
struct StudyTweaks {
  std::vector<dsl::Override> set;
  std::vector<int> only;
  bool empty() const { return set.empty() && only.empty(); }
};

// Reads and expands a study file. InputError with file:line:col for a malformed study (unknown
// key, empty range, ragged zip, a value without a number where a range needs one).
StudyPlan load_study(const std::filesystem::path& file, const StudyTweaks& tweaks = {});

// The overrides a variant's run is given: study.set, the variant's settings, its seed.
std::vector<dsl::Override> overrides_of(const StudyPlan& plan, const Variant& v);

// Loads every variant's resolved scenario and hands it to `check` (which compiles and validates
// it); every variant's problems in one InputError, each message naming the variant.
void validate_variants(const StudyPlan& plan, const std::function<void(const dsl::LoadedScenario&)>& check);

}  // namespace blaberus::study
