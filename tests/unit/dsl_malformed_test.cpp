// Malformed scenario files (tests/data/bad/*.yaml): every one must be rejected as bad input,
// with exit code 2, a message naming the file and the right line, the expected words, no
// sanitizer report, and (for `run`) no run folder. The same files go through
// dsl::load_scenario in-process, so ASan/UBSan watch the parser directly.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/errors.h"
#include "dsl/resolve.h"
#include "dsl/scenario.h"
#include "dsl/tree.h"
#include "model/model.h"
#include "tasks/task.h"

namespace blaberus {
namespace {

namespace fs = std::filesystem;

const fs::path kBadDir = fs::path(BLABERUS_TEST_DATA) / "bad";
const fs::path kSourceDir = BLABERUS_SOURCE_DIR;

// One malformed file: where its first error must point and what it must say.
// line == 0: the problem has no line (binary input): the message names the file without
// ":line:col". A cycle of extends is reported at the extends entry that closes it.
struct BadCase {
  const char* file;
  int line;
  std::vector<std::string> expect;
  const char* where = nullptr;  // the file the location is in, when not `file` (a cycle closes elsewhere)
};

// clang-format off
const std::vector<BadCase> kCases = {
  {"ik_weights_missing.yaml",        5, {"'ik.weights.rear'", "weights file 'nothing.json' not found"}},
  {"ik_weights_wrong_leg.yaml",      5, {"'ik.weights.front'", "does not fit leg RF", "network is for a rear leg"}},
  {"ik_weights_corrupt.yaml",        5, {"'ik.weights.rear'", "is not a valid weights file", "not valid JSON"}},
  {"ik_box_reversed.yaml",           5, {"'ik_grid.boxes.front.x'", "min is above its max"}},
  {"ik_unknown_method.yaml",         4, {"'ik.method'", "'newton' is not one of nn | mmp"}},
  {"ik_train_left_leg.yaml",         4, {"'ik_train.leg'", "not a right-side leg"}},
  {"unknown_key.yaml",               5, {"'workspace.samples_per_jiont'", "unknown key", "did you mean 'samples_per_joint'?"}},
  {"unknown_top_key.yaml",           3, {"'backnd'", "unknown key", "did you mean 'backend'?"}},
  {"unknown_robot_key.yaml",         7, {"'robot.legs.front.femurr'", "unknown key", "did you mean 'femur'?"}},
  {"wrong_unit_length_for_angle.yaml", 6, {"'robot.legs.front.coxa_inclination'", "'30 in' is a length; expected an angle", "rad, deg"}},
  {"missing_unit.yaml",              4, {"'workspace.grid_cell'", "'0.25' has no unit; expected a length"}},
  {"unknown_unit.yaml",              4, {"'workspace.grid_cell'", "unknown unit 'inch'"}},
  {"unit_power_overflow.yaml",       5, {"'workspace.grid_cell'", "unknown unit 'm^2147483647'"}},
  {"unit_power_int_min.yaml",        5, {"'workspace.grid_cell'", "unknown unit 'm^-2147483648'"}},
  {"list_for_number.yaml",           4, {"'workspace.grid_cell'", "expected a length, got a list"}},
  {"text_for_int.yaml",              4, {"'workspace.samples_per_joint'", "expected a whole number, got 'many'"}},
  {"unknown_enum.yaml",              3, {"'backend'", "'kinematik' is not one of", "did you mean 'kinematic'?"}},
  {"unknown_enum_figure_format.yaml", 4, {"'output.figure_formats[1]'", "'svgg' is not one of", "did you mean 'svg'?"}},
  {"missing_task.yaml",              2, {"'task'", "required key is missing"}},
  {"missing_schema_version.yaml",    2, {"'schema_version'", "required key is missing"}},
  {"extends_missing.yaml",           2, {"'extends'", "file 'no_such_base.yaml' not found"}},
  {"extends_not_a_file_name.yaml",   2, {"'extends'", "expected a file name"}},
  {"robot_missing.yaml",             3, {"'robot'", "robot file 'robots/no_such_robot.yaml' not found"}},
  {"cycle_a.yaml",                   2, {"'extends'", "cyclic extends", "cycle_a.yaml -> cycle_b.yaml -> cycle_a.yaml"}, "cycle_b.yaml"},
  {"cycle_b.yaml",                   2, {"'extends'", "cyclic extends", "cycle_b.yaml -> cycle_a.yaml -> cycle_b.yaml"}, "cycle_a.yaml"},
  {"extends_self.yaml",              2, {"'extends'", "cyclic extends", "extends_self.yaml -> extends_self.yaml"}},
  {"yaml_unclosed_bracket.yaml",     5, {"YAML syntax error", "end of sequence flow not found"}},
  {"yaml_bad_indent.yaml",           5, {"YAML syntax error"}},
  {"yaml_tag.yaml",                  3, {"YAML tag '!include' is not part of the scenario language"}},
  {"key_is_list.yaml",               3, {"a key must be a plain name, not a list"}},
  {"empty.yaml",                     1, {"file is empty"}},
  {"only_comments.yaml",             1, {"file is empty"}},
  {"binary_garbage.yaml",            0, {"NUL bytes"}},
  {"binary_no_nul.yaml",             1, {"is not UTF-8 text"}},
  {"invalid_utf8.yaml",              4, {"UTF-8"}},
  {"top_level_list.yaml",            1, {"the top level must be a mapping of keys, got a list"}},
  {"duplicate_key.yaml",             6, {"'samples_per_joint'", "key is given twice", "first at line 4"}},
  {"huge_number.yaml",               6, {"'robot.legs.front.coxa_inclination'", "'1e400 deg' is out of range"}},
  {"nan_yaml.yaml",                  6, {"'robot.legs.front.coxa_inclination'", "'.nan' is not a number"}},
  {"nan_deg.yaml",                   6, {"'robot.legs.front.coxa_inclination'", "'nan deg' is not a finite number"}},
  {"infinity.yaml",                  4, {"'workspace.grid_cell'", "'inf in' is not a finite number"}},
  {"infinity_yaml.yaml",             6, {"'robot.legs.rear.femur'", "'.inf' is not a number"}},
  {"unknown_param.yaml",             4, {"'workspace.samples_per_joint'", "unknown parameter '${smaples}'", "params:"}},
  {"cyclic_params.yaml",             4, {"'params.a'", "cyclic ${...} references"}},
  {"length_plus_angle.yaml",         8, {"'robot.legs.front.coxa_inclination'", "cannot add length to angle"}},
  {"division_by_zero.yaml",          6, {"'workspace.grid_cell'", "division by zero"}},
  {"expression_unclosed.yaml",       4, {"'workspace.grid_cell'", "missing ')'"}},
  {"samples_too_small.yaml",         4, {"'workspace.samples_per_joint'", "value 1 is below the minimum 2"}},
  {"samples_too_large.yaml",         4, {"'workspace.samples_per_joint'", "value 100000 is above the maximum 1000"}},
  {"samples_override_too_small.yaml", 5, {"'workspace.samples.ft'", "value 1 is below the minimum 2"}},
  {"rom_min_above_max.yaml",         6, {"'robot.rom.design.RF.gamma'", "range minimum is above its maximum"}},
  {"rom_missing_joint.yaml",        10, {"'robot.rom.partial.RM'", "gives no range for joint RM.ft"}},
  {"unknown_rom.yaml",               4, {"'workspace.rom'", "no ROM set named 'desgn'", "design"}},
  {"unknown_leg.yaml",               4, {"'workspace.legs'", "unknown leg 'XM'"}},
  {"deep_nesting.yaml",              4, {"nesting is deeper than 64 levels"}},
  {"deep_nesting_unclosed.yaml",     5, {"nesting is deeper than 64 levels"}},
  {"deep_nesting_100.yaml",          4, {"nesting is deeper than 64 levels"}},
  {"alias_bomb.yaml",                4, {"more than 500,000 nodes"}},
  {"pneumatics_unknown_key.yaml",    8, {"'robot.pneumatics.muscle_types.dmsp20.alpha00'", "unknown key", "did you mean 'alpha0'?"}},
  {"pneumatics_polytropic_too_high.yaml", 6, {"'robot.pneumatics.polytropic_exponent'", "above the maximum 1.4"}},
  {"pneumatics_pressure_as_length.yaml", 7, {"'robot.pneumatics.supply.regulator_pressure_gauge'", "'90 in' is a length; expected a pressure"}},
  {"pneumatics_unknown_muscle_type.yaml", 11, {"'robot.pneumatics.joints.front.cf.flexor.muscles[0].type'", "unknown muscle type 'dmsp99'", "dmsp20"}},
  {"pneumatics_unknown_valve_model.yaml", 5, {"'pneumatics.valve_model'", "did you mean 'switching'?"}},
  {"joint_step_unknown_joint.yaml",  5, {"'joint_step.joint'", "no joint named 'RF.cff'"}},
  {"pressure_step_unknown_line.yaml", 5, {"'pressure_step.line'", "no pressure line named 'RF.cf.flexer'", "RF.cf.flexor"}},
  {"pressure_step_zero_step.yaml",   5, {"'pressure_step.to'", "the step has zero size"}},
  {"pressure_step_after_end.yaml",   5, {"'pressure_step.step_time'", "the step comes after the end of the run"}},
  {"pressure_step_control_rate.yaml", 5, {"'pressure_step.control_rate'", "not a whole number of pneumatics.substep"}},
  {"initial_offset_unknown_joint.yaml", 5, {"'walking.initial.offsets.gama'", "no leg of Robot V has a joint 'gama'", "gamma, beta"}},
  {"initial_offset_beyond_rom.yaml", 7, {"'walking.initial.offsets.gamma'", "RF.gamma would be -3.35 deg, outside its ROM"}},
  {"joint_gains_unknown_joint.yaml", 6, {"'joint_control.joint_gains.RM.gamma'", "no joint named 'RM.gamma'"}},
  {"force_map_missing_file.yaml",    5, {"'muscle_force_map.data'", "no_such_force_map.csv' not found"}},
  {"force_map_bad_header.yaml",      2, {"expected the header 'pressure_kPa,length_mm,force_N'"}, "csv/bad_header.csv"},
  {"force_map_bad_number.yaml",      5, {"'26x7' is not a number"}, "csv/bad_number.csv"},
  {"force_map_negative_force.yaml",  3, {"negative force"}, "csv/negative_force.csv"},
  {"animal_comparison_unknown_rom.yaml", 6, {"'output.animal_comparison.rom'", "no ROM set 'animl'", "animal, before_tuning"}},
  {"animal_csv_missing.yaml",        6, {"'output.animal_comparison.animal_csv'", "no_such_animal.csv' not found"}},
  {"animal_csv_ragged.yaml",         4, {"2 cells where the header has 3"}, "csv/animal_ragged.csv"},
  {"animal_csv_unknown_joint.yaml",  2, {"column 'RM.gamma' names no joint of the robot"}, "csv/animal_unknown_joint.csv"},
};
// clang-format on

// gtest prints a failing case's parameter: show the file, not the bytes.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file << " (line " << c.line << ")"; }

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A fresh, empty directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("blaberus-malformed-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct CliResult {
  int exit_code = -1;  // -1: did not exit normally (a signal)
  std::string out, err;
};

// Runs the built CLI in `cwd` (so a stray output/ folder would show), capturing stdout and
// stderr separately.
CliResult run_cli(const std::vector<std::string>& args, const fs::path& cwd) {
  const fs::path out = cwd.parent_path() / (cwd.filename().string() + ".stdout");
  const fs::path err = cwd.parent_path() / (cwd.filename().string() + ".stderr");
  // System libraries (fontconfig under PLplot) keep one-time caches that LeakSanitizer reports at
  // the end of a successful run; the test preset suppresses them, so do the same here.
  std::string cmd = "cd " + shell_quote(cwd.string()) + " && ";
  if (const fs::path supp = kSourceDir / "tests/lsan.supp"; fs::exists(supp))
    cmd += "LSAN_OPTIONS=" + shell_quote("suppressions=" + supp.string() + ":print_suppressions=0") + "${LSAN_OPTIONS:+:$LSAN_OPTIONS} ";
  cmd += shell_quote(BLABERUS_CLI);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " >" + shell_quote(out.string()) + " 2>" + shell_quote(err.string()) + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// The first "error:" line of the output.
std::string first_error_line(const std::string& err) {
  std::istringstream in(err);
  std::string line;
  while (std::getline(in, line))
    if (line.find(": error: ") != std::string::npos) return line;
  return {};
}

// Sanitizer reports can be megabytes long (a stack overflow lists every frame).
std::string head(const std::string& s, std::size_t n = 4000) {
  return s.size() <= n ? s : s.substr(0, n) + "\n[... " + std::to_string(s.size() - n) + " more bytes]";
}

void expect_no_sanitizer_report(const CliResult& r) {
  for (const char* bad : {"AddressSanitizer", "LeakSanitizer", "runtime error", "UndefinedBehaviorSanitizer",
                          "internal error", "terminate called"}) {
    EXPECT_EQ(r.err.find(bad), std::string::npos) << "'" << bad << "' in stderr:\n" << head(r.err);
    EXPECT_EQ(r.out.find(bad), std::string::npos) << "'" << bad << "' in stdout:\n" << head(r.out);
  }
}

// Exit 2; the first error names the file (and the expected line); the expected words appear.
void expect_rejected(const CliResult& r, const fs::path& file, const BadCase& c) {
  EXPECT_EQ(r.exit_code, 2) << "stdout:\n" << head(r.out) << "\nstderr:\n" << head(r.err);
  expect_no_sanitizer_report(r);
  const std::string first = first_error_line(r.err);
  ASSERT_FALSE(first.empty()) << "no 'error:' line in stderr:\n" << head(r.err);
  const fs::path at = c.where ? file.parent_path() / c.where : file;
  const std::string where = c.line > 0 ? at.string() + ":" + std::to_string(c.line) + ":" : at.string() + ": error: ";
  EXPECT_EQ(first.rfind(where, 0), 0u) << "expected the first error to start with '" << where << "', got:\n"
                                       << first << "\nfull stderr:\n" << head(r.err);
  for (const auto& w : c.expect) EXPECT_NE(r.err.find(w), std::string::npos) << "missing '" << w << "' in:\n" << head(r.err);
}

// Everything a directory holds, recursively (for "nothing was written").
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> v;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return v;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) v.push_back(fs::relative(e.path(), dir).string());
  return v;
}

std::string case_name(const ::testing::TestParamInfo<BadCase>& info) {
  std::string s = fs::path(info.param.file).stem().string();
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

class MalformedScenario : public ::testing::TestWithParam<BadCase> {
 protected:
  fs::path file() const { return kBadDir / GetParam().file; }
};

TEST(MalformedScenarioFiles, EveryFileInTheDirectoryHasACase) {
  std::set<std::string> listed;
  for (const auto& c : kCases) listed.insert(c.file);
  EXPECT_EQ(listed.size(), kCases.size()) << "a file is listed twice";
  std::set<std::string> on_disk;
  for (const auto& e : fs::directory_iterator(kBadDir))
    if (e.is_regular_file()) on_disk.insert(e.path().filename().string());
  for (const auto& f : on_disk) EXPECT_TRUE(listed.count(f)) << f << " in tests/data/bad has no expectation";
  for (const auto& f : listed) EXPECT_TRUE(on_disk.count(f)) << f << " is expected but missing";
  EXPECT_GE(on_disk.size(), 30u);
}

TEST_P(MalformedScenario, ValidateRejectsWithExitCode2AndTheRightLine) {
  TempDir cwd;
  const auto r = run_cli({"validate", file().string()}, cwd.path());
  expect_rejected(r, file(), GetParam());
  EXPECT_NE(r.err.find("1 of 1 file(s) have errors"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find(": ok"), std::string::npos) << r.out;
  EXPECT_TRUE(listing(cwd.path()).empty()) << "validate wrote files";
}

TEST_P(MalformedScenario, RunRejectsWithoutMakingARunFolder) {
  TempDir cwd;
  const fs::path out = cwd.path() / "run-out";
  const auto r = run_cli({"run", file().string(), "--out", out.string()}, cwd.path());
  expect_rejected(r, file(), GetParam());
  EXPECT_FALSE(fs::exists(out)) << "--out directory was created for bad input; it holds:\n"
                                << testing::PrintToString(listing(out));
  EXPECT_TRUE(listing(cwd.path()).empty()) << "run wrote into its working directory: "
                                           << testing::PrintToString(listing(cwd.path()));
  EXPECT_EQ(r.out.find("run "), std::string::npos) << "run announced a run folder:\n" << r.out;
}

// The steps `blaberus run` takes before a run folder exists, in-process.
void load_compile_validate(const fs::path& f, const std::vector<dsl::Override>& o = {}) {
  tasks::compile_and_validate(dsl::load_scenario(f, o));
}

TEST_P(MalformedScenario, InProcessLoadThrowsInputError) {
  const auto& c = GetParam();
  try {
    load_compile_validate(file());
    ADD_FAILURE() << c.file << " was accepted";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    const auto& d = e.diagnostics().front();
    EXPECT_EQ(d.loc.line, c.line) << e.what();
    EXPECT_EQ(fs::path(d.loc.file).filename().string(), fs::path(c.where ? c.where : c.file).filename().string()) << e.what();
    const std::string what = e.what();
    for (const auto& w : c.expect) EXPECT_NE(what.find(w), std::string::npos) << "missing '" << w << "' in:\n" << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << c.file << ": expected InputError, got " << typeid(e).name() << ": " << e.what();
  } catch (...) {
    ADD_FAILURE() << c.file << ": expected InputError, got a non-std exception";
  }
}

TEST_P(MalformedScenario, InProcessParseOfTheRawTextThrowsOnlyInputError) {
  // The parser alone, on the file's bytes (no extends): whatever it says, only InputError.
  const std::string text = read_file(file());
  try {
    dsl::Node tree = dsl::parse_yaml(text, GetParam().file);
    dsl::evaluate_params(tree);
    dsl::ParseContext ctx;
    dsl::Scenario s;
    dsl::read_value(tree, s, "", ctx, {});
    (void)dsl::to_json(tree);
    if (ctx.diags.empty()) (void)dsl::resolved_json(s).dump();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got " << typeid(e).name() << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(BadFiles, MalformedScenario, ::testing::ValuesIn(kCases), case_name);

// ---------------------------------------------------------------------------------------------
// --set with bad values, on a valid scenario.
struct BadSet {
  const char* name;
  std::string set;
  std::vector<std::string> expect;
};
void PrintTo(const BadSet& b, std::ostream* os) { *os << "--set " << b.set; }

const std::vector<BadSet> kBadSets = {
    {"text_for_int", "workspace.samples_per_joint=abc",
     {"--set workspace.samples_per_joint: error:", "expected a whole number, got 'abc'"}},
    {"invalid_yaml", "workspace.legs=[RF", {"--set workspace.legs: error:", "is not valid YAML"}},
    {"no_equals", "workspace.samples_per_joint", {"expected key.path=value"}},
    {"empty_key", "=5", {"expected key.path=value"}},
    {"below_minimum", "workspace.samples_per_joint=1", {"value 1 is below the minimum 2"}},
    {"length_for_angle", "robot.legs.front.coxa_inclination=3 in", {"'3 in' is a length; expected an angle"}},
    {"angle_for_length", "robot.legs.front.femur=5 deg", {"'5 deg' is an angle; expected a length"}},
    {"unknown_key", "workspace.gird_cell=1 in", {"'workspace.gird_cell'", "did you mean 'grid_cell'?"}},
    {"index_past_end", "workspace.legs.5=RF", {"index 5 is past the end of a list of 1"}},
    {"inside_a_value", "name.x=1", {"cannot set 'x' inside a single value"}},
    {"empty_part", "workspace..x=1", {"empty part in key path"}},
    {"unknown_enum", "backend=kinematik", {"did you mean 'kinematic'?"}},
    {"nan", "workspace.grid_cell=nan in", {"not a finite number"}},
    {"unknown_param", "workspace.grid_cell=${nope}", {"unknown parameter '${nope}'"}},
};

class BadOverride : public ::testing::TestWithParam<BadSet> {};

TEST_P(BadOverride, ValidateAndRunRejectIt) {
  const fs::path scenario = kSourceDir / "scenarios/workspace_front.yaml";
  for (const bool run : {false, true}) {
    SCOPED_TRACE(run ? "run" : "validate");
    TempDir cwd;
    const fs::path out = cwd.path() / "run-out";
    std::vector<std::string> args = run ? std::vector<std::string>{"run", scenario.string(), "--out", out.string()}
                                        : std::vector<std::string>{"validate", scenario.string()};
    args.push_back("--set");
    args.push_back(GetParam().set);
    const auto r = run_cli(args, cwd.path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    expect_no_sanitizer_report(r);
    for (const auto& w : GetParam().expect) EXPECT_NE(r.err.find(w), std::string::npos) << "missing '" << w << "' in:\n" << head(r.err);
    EXPECT_FALSE(fs::exists(out));
    EXPECT_TRUE(listing(cwd.path()).empty());
  }
}

TEST_P(BadOverride, InProcessThrowsInputError) {
  try {
    load_compile_validate(kSourceDir / "scenarios/workspace_front.yaml", {dsl::parse_override(GetParam().set)});
    ADD_FAILURE() << "--set " << GetParam().set << " was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& w : GetParam().expect) EXPECT_NE(what.find(w), std::string::npos) << "missing '" << w << "' in:\n" << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got " << typeid(e).name() << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(BadSets, BadOverride, ::testing::ValuesIn(kBadSets),
                         [](const ::testing::TestParamInfo<BadSet>& i) { return std::string(i.param.name); });

// ---------------------------------------------------------------------------------------------
// Control: the harness does see a good run (exit 0, --out filled), so "not filled" above means
// something.
TEST(MalformedScenarioControl, ValidScenarioValidatesAndRunFillsOut) {
  TempDir cwd;
  const fs::path scenario = kSourceDir / "scenarios/workspace_front.yaml";
  const auto v = run_cli({"validate", scenario.string()}, cwd.path());
  EXPECT_EQ(v.exit_code, 0) << v.err;
  const fs::path out = cwd.path() / "run-out";
  const auto r = run_cli({"run", scenario.string(), "--out", out.string(), "--quiet", "--set",
                          "workspace.samples_per_joint=2", "--set", "output.figure_formats=[svg]"},
                         cwd.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expect_no_sanitizer_report(r);
  EXPECT_FALSE(listing(out).empty());
}

// ---------------------------------------------------------------------------------------------
// Generated inputs.

// Random bytes (with and without NULs) and random mutations of a shipped scenario: the parser
// and the typed read throw InputError or nothing.
TEST(MalformedScenarioGenerated, RandomBytesAndMutationsThrowOnlyInputError) {
  std::mt19937 rng(20261213);
  // The shipped default scenario with its robot file written inline: a complete, valid document.
  std::string scenario = read_file(kSourceDir / "scenarios/workspace_right_legs.yaml");
  const std::string robot_ref = "robot: robots/robot5.yaml\n";
  ASSERT_NE(scenario.find(robot_ref), std::string::npos);
  scenario.erase(scenario.find(robot_ref), robot_ref.size());
  const std::string base = scenario + "\nrobot:\n" + [] {
    std::string robot = read_file(kSourceDir / "scenarios/robots/robot5.yaml");
    std::string indented = "  ";
    for (char c : robot) {
      indented += c;
      if (c == '\n') indented += "  ";
    }
    return indented;
  }();
  {
    // Unmutated, it is a valid scenario (so the mutations start from something that types).
    dsl::Node tree = dsl::parse_yaml(base, "base.yaml");
    dsl::evaluate_params(tree);
    dsl::ParseContext ctx;
    dsl::Scenario s;
    dsl::read_value(tree, s, "", ctx, {});
    ASSERT_TRUE(ctx.diags.empty()) << InputError(ctx.diags).what();
    EXPECT_NO_THROW((void)model::compile_model(s.robot, s.workspace.rom, &ctx.sources));
  }
  const std::string alphabet = "[]{}:,-#&*!|>'\"%@` \n\t${}()+-*/.0123456789e abcdefinmdegs";
  for (int i = 0; i < 400; ++i) {
    std::string text;
    if (i % 2 == 0) {
      const std::size_t n = rng() % 300;
      for (std::size_t k = 0; k < n; ++k) text += static_cast<char>(i % 4 == 0 ? rng() % 256 : 1 + rng() % 255);
    } else {
      text = base;
      const int edits = 1 + static_cast<int>(rng() % 8);
      for (int k = 0; k < edits && !text.empty(); ++k) {
        const std::size_t at = rng() % text.size();
        switch (rng() % 3) {
          case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
          case 1: text.erase(at, 1 + rng() % 5); break;
          default: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        }
      }
    }
    SCOPED_TRACE("input " + std::to_string(i));
    try {
      dsl::Node tree = dsl::parse_yaml(text, "generated.yaml");
      dsl::evaluate_params(tree);
      dsl::ParseContext ctx;
      dsl::Scenario s;
      dsl::read_value(tree, s, "", ctx, {});
      (void)dsl::to_json(tree);
      if (ctx.diags.empty()) {
        (void)dsl::resolved_json(s);
        (void)model::compile_model(s.robot, s.workspace.rom, &ctx.sources);
      }
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << "expected InputError, got " << typeid(e).name() << ": " << e.what() << "\ninput:\n" << text;
    }
  }
}

// A long chain of unary minus signs in an expression. The expression parser recurses once per
// sign without a bound; with about 100,000 signs the CLI dies of a stack overflow instead of
// reporting bad input (see the report of the malformed-input tests).
TEST(MalformedScenarioGenerated, LongSignChainIsBadInputNotAStackOverflow) {
  TempDir dir;
  const fs::path f = dir.path() / "sign_chain.yaml";
  {
    std::ofstream o(f);
    o << "schema_version: 1\nextends: " << (kSourceDir / "scenarios/workspace_right_legs.yaml").string()
      << "\nworkspace:\n  grid_cell: " << std::string(100001, '-') << "1 in + 1 in\n";
  }
  TempDir cwd;
  const auto r = run_cli({"validate", f.string()}, cwd.path());
  EXPECT_EQ(r.exit_code, 2) << head(r.err);
  expect_no_sanitizer_report(r);
  EXPECT_NE(r.err.find(f.string() + ":4:"), std::string::npos) << head(r.err);
}

// Flow brackets nested past yaml-cpp's own guard: its exception says only "bad file".
TEST(MalformedScenarioGenerated, NestingPastTheParsersGuardNamesTheDepthLimit) {
  TempDir dir;
  const fs::path f = dir.path() / "deep_600.yaml";
  {
    std::ofstream o(f);
    o << "schema_version: 1\nparams:\n  x: " << std::string(600, '[') << std::string(600, ']') << "\n";
  }
  TempDir cwd;
  const auto r = run_cli({"validate", f.string()}, cwd.path());
  EXPECT_EQ(r.exit_code, 2) << head(r.err);
  EXPECT_NE(r.err.find(f.string() + ":3:"), std::string::npos) << head(r.err);
  EXPECT_NE(r.err.find("nesting is deeper than 64 levels"), std::string::npos) << head(r.err);
  EXPECT_EQ(r.err.find("bad file"), std::string::npos) << head(r.err);
}

// Parameters that use later parameters twice: p0 = ${p1} + ${p1}, p1 = ${p2} + ${p2}, ... Each
// reference to a not-yet-resolved parameter re-evaluates its whole expression, so the work doubles
// with every line (18 lines take about 30 s in a sanitizer build). 40 lines must still be quick.
TEST(MalformedScenarioGenerated, ParameterChainIsNotExponential) {
  TempDir dir;
  const fs::path f = dir.path() / "param_doubling.yaml";
  {
    std::ofstream o(f);
    o << "schema_version: 1\nextends: " << (kSourceDir / "scenarios/workspace_right_legs.yaml").string() << "\nparams:\n";
    for (int i = 0; i < 40; ++i) o << "  p" << i << ": ${p" << i + 1 << "} + ${p" << i + 1 << "}\n";
    o << "  p40: 1 mm\n";
  }
  TempDir cwd;
  const auto r = run_cli({"--version"}, cwd.path());  // warm-up: the CLI exists
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string cmd = "timeout 30 " + shell_quote(BLABERUS_CLI) + " validate " + shell_quote(f.string()) + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 124) << "validate of a 44-line file did not finish in 30 s";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace blaberus
