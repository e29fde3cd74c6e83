// blaberus hw calibrate angles | pressures: the seed's calibration (8.5.2) as a procedure at the
// terminal, or a fit of (reading, value) pairs from a CSV (--from). Angles: each joint driven to
// its flexed end, its extended end and the middle (both muscles at supply), the operator typing
// the angle measured there; the fit gives table 11's b and m per joint. Pressures: every chosen
// line vented (its zero), then held at a few levels by a pressure loop, the operator typing a
// reference gauge's reading at each; the fit gives m and b per line. Each run also writes its
// pairs beside the output (NAME.pairs.csv) so the fit can be redone with --from. A fit whose
// residual exceeds --max-residual is reported and nothing is written (exit 1) unless
// --accept-poor.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <numbers>

#include "assemble/hardware_session.h"
#include "assemble/scenario_sensors.h"
#include "cli/commands.h"
#include "cli/hw_operator.h"
#include "cli/hw_tools.h"
#include "common/atomic_file.h"
#include "common/errors.h"
#include "plant/calibration_fit.h"

namespace blaberus::cli {
namespace {

constexpr double kPsi = 6894.757293168361;
constexpr double kTableFull = 255;  // both files store 8-bit counts (seed 8.1)

struct CalibrateArgs {
  HwScenarioArgs scenario;
  std::string out, from;
  std::vector<std::string> only;
  double max_residual = -1;  // per kind when not given
  double settle = 1.5, average = 0.3;
  std::vector<double> levels{25, 50, 75};
  bool force = false, accept_poor = false, allow_non_terminal = false;
};

std::filesystem::path pairs_path(const std::filesystem::path& out) {
  return out.parent_path() / (out.stem().string() + ".pairs.csv");
}

std::string now_text() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return buf;
}

std::vector<std::string> joint_names(const seam::PlantLayout& lay) {
  std::vector<std::string> v;
  for (int j = 0; j < lay.joint_count(); ++j) v.push_back(lay.joint_name(j));
  return v;
}

std::vector<std::string> line_names(const seam::PlantLayout& lay) {
  std::vector<std::string> v;
  for (int j = 0; j < lay.joint_count(); ++j) v.push_back(lay.joint_name(j) + ".flexor"), v.push_back(lay.joint_name(j) + ".extensor");
  return v;
}

// The indices of `names` that --only selects (a name, or a joint for its lines); all when empty.
std::vector<int> selection(const std::vector<std::string>& names, const std::vector<std::string>& only, const std::string& what) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(names.size()); ++i) {
    const auto& n = names[static_cast<std::size_t>(i)];
    bool take = only.empty();
    for (const auto& o : only) take = take || n == o || n.rfind(o + ".", 0) == 0;
    if (take) out.push_back(i);
  }
  for (const auto& o : only) {
    bool found = false;
    for (const auto& n : names) found = found || n == o || n.rfind(o + ".", 0) == 0;
    if (!found) throw InputError(SourceLoc{"--only"}, "", fmt::format("no {} called '{}'", what, o), fmt::format("e.g. {}", names.front()));
  }
  return out;
}

// Prints the fits; returns whether every one is good.
bool report_fits(const std::vector<hardware::ChannelFit>& fits, bool angles, const std::function<std::string(const std::string&)>& before) {
  bool good = true;
  fmt::print("{:<20} {:>6} {:>10} {:>10} {:>10}  {}\n", "channel", "points", "b", "m", angles ? "resid deg" : "resid psi", "before; note");
  for (const auto& f : fits) {
    const double b = angles ? hardware::angle_b(f.fit) : f.fit.intercept, m = angles ? hardware::angle_m(f.fit) : f.fit.slope;
    fmt::print("{:<20} {:>6} {:>10.3f} {:>10.4f} {:>10.2f}  {}{}{}\n", f.channel, f.fit.points, b, m, f.fit.max_residual, before(f.channel),
               f.problem.empty() ? "" : "; ", f.problem);
    good = good && !f.poor;
  }
  return good;
}

void write_results(const CalibrateArgs& a, const std::string& content, const std::vector<hardware::CalibrationPair>& pairs, const std::string& what,
                   bool good, bool from_file) {
  const std::filesystem::path out(a.out);
  if (!from_file) write_file_atomic(pairs_path(out), hardware::calibration_pairs_csv(pairs, what));
  if (!good && !a.accept_poor) {
    fmt::print("hw calibrate: a fit is poor; nothing written to {}{}\n", out.string(),
               from_file ? "" : fmt::format(" (the pairs are in {}: measure the poor channels again, or --accept-poor)", pairs_path(out).string()));
    set_exit_code(1);
    return;
  }
  write_file_atomic(out, content);
  fmt::print("hw calibrate: wrote {}{}\n", out.string(), good ? "" : " (with poor fits: --accept-poor)");
}

void check_out(const CalibrateArgs& a) {
  if (std::filesystem::exists(a.out) && !a.force)
    throw InputError(SourceLoc{a.out}, "", "the calibration file exists: a calibration is not overwritten by accident", "another -o, or --force");
  const auto parent = std::filesystem::path(a.out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

std::vector<double> valves_for(int valve_count, std::initializer_list<int> open) {
  std::vector<double> d(static_cast<std::size_t>(valve_count), 0.0);
  for (int v : open) d[static_cast<std::size_t>(v)] = 1.0;
  return d;
}

void calibrate_angles(const CalibrateArgs& a) {
  const auto hw = load_hw_scenario(a.scenario);
  const auto& model = hw->model;
  const auto lay = seam::layout_of(model);
  const auto names = joint_names(lay);
  const double bound = a.max_residual > 0 ? a.max_residual : 2.0;
  const auto previous = assemble::robot_calibration(hw->loaded, model);
  std::vector<hardware::CalibrationPair> pairs;
  std::function<std::string(const std::string&)> before = [](const std::string&) { return std::string("-"); };
  std::unique_ptr<assemble::HardwareSession> session;
  check_out(a);
  if (!a.from.empty()) {
    pairs = hardware::load_calibration_pairs(a.from, names);
  } else {
    const auto joints = selection(names, a.only, "joint");
    require_terminal(a.allow_non_terminal, "hw calibrate", "--allow-non-terminal");
    install_hw_stop_signals();
    // The joints go to their mechanical stops: the soft limits would hold them short of them.
    session = std::make_unique<assemble::HardwareSession>(hw->loaded, model, assemble::HardwareSessionOptions{.soft_limits = false});
    session->set_stop(&hw_stop_flag());
    Operator op(*session);
    const auto& cal = session->plant().calibration();
    const double to8 = kTableFull / cal.full();
    before = [&cal, &lay, to8](const std::string& joint) {
      const auto& m = cal.angle_map(lay.find_joint(joint));
      return fmt::format("b {:.1f} m {:.3f}", m.offset * to8, m.gain * to8 * std::numbers::pi / 180.0);
    };
    const int nv = session->valve_count();
    fmt::print("hw calibrate angles: {} joints; each is driven to its flexed end, its extended end and the middle. Measure the angle there\n"
               "(engine convention, degrees, as blaberus fk reports it) and type it; s skips a point, q quits.\n", joints.size());
    bool quit = false;
    for (int j : joints) {
      if (quit) break;
      const int base = j * seam::kValvesPerJoint;  // flexor inlet, flexor outlet, extensor inlet, extensor outlet
      const std::pair<const char*, std::vector<double>> points[] = {
          {"flexed end", valves_for(nv, {base + 0, base + 3})}, {"extended end", valves_for(nv, {base + 2, base + 1})}, {"middle", valves_for(nv, {base + 0, base + 2})}};
      const auto& jc = session->plant().channel_map().joints[static_cast<std::size_t>(j)];
      for (const auto& [label, duties] : points) {
        MeanReadings r;
        if (!session->hold(a.settle, duties) || !mean_readings(*session, a.average, duties, r)) throw RunError("calibration stopped: " + session->fault());
        const double ca = r.counts[static_cast<std::size_t>(jc.angle[0])] * to8, cb = r.counts[static_cast<std::size_t>(jc.angle[1])] * to8;
        const auto v = op.ask_number(fmt::format("{} at its {} reads a {:.1f} b {:.1f}: measured angle [deg]: ", names[static_cast<std::size_t>(j)], label, ca, cb), duties);
        if (!v && !session->fault().empty()) throw RunError("calibration stopped: " + session->fault());
        if (!v) { quit = true; break; }
        if (*v) pairs.push_back({names[static_cast<std::size_t>(j)], hardware::to4(ca), hardware::to4(**v), 0});
      }
      // Back to rest: both muscles vented.
      if (!session->hold(1.0, valves_for(nv, {base + 1, base + 3}))) throw RunError("calibration stopped: " + session->fault());
    }
    session->safe_state();
    if (pairs.empty()) throw RunError("no angle was measured; nothing to fit");
  }
  const auto fits = hardware::fit_channels(pairs, bound);
  fmt::print("angle fits (reading = b + m * deg, 8-bit counts; bound {:.2f} deg):\n", bound);
  const bool good = report_fits(fits, true, before);
  std::string content;
  if (good || a.accept_poor)
    content = hardware::joint_calibration_csv(fits, previous ? &*previous : nullptr, lay,
                                              fmt::format("Written by blaberus hw calibrate angles on {} for {}", now_text(), hw->loaded.scenario.name));
  write_results(a, content, pairs, "joint angle readings at measured angles [deg]", good, !a.from.empty());
}

void calibrate_pressures(const CalibrateArgs& a) {
  const auto hw = load_hw_scenario(a.scenario);
  const auto& model = hw->model;
  const auto lay = seam::layout_of(model);
  const auto names = line_names(lay);
  const double bound = a.max_residual > 0 ? a.max_residual : 1.0;
  std::vector<hardware::CalibrationPair> pairs;
  check_out(a);
  // The previous lines (and the pressure loop's estimate while calibrating) come from the board's
  // current calibration; --from needs no board, but reads the same file.
  const auto previous = hardware::load_pressure_calibration(
      dsl::path_from_key(hw->loaded, "hardware.pressure_calibration", hw->loaded.scenario.hardware.pressure_calibration), lay);
  const auto before = [&](const std::string& line) {
    for (int l = 0; l < static_cast<int>(names.size()); ++l)
      if (names[static_cast<std::size_t>(l)] == line) {
        const auto& p = previous.lines[static_cast<std::size_t>(l)];
        return fmt::format("m {:.4f} b {:.3f}", p.m, p.b);
      }
    return std::string("-");
  };
  if (!a.from.empty()) {
    pairs = hardware::load_calibration_pairs(a.from, names);
  } else {
    const auto lines = selection(names, a.only, "pressure line");
    for (double level : a.levels)
      if (!(level > 0) || level * kPsi > hw->loaded.scenario.hardware.safety.max_line_pressure.si)
        throw InputError(SourceLoc{"--levels"}, "", fmt::format("level {} psi is not between 0 and hardware.safety.max_line_pressure", level), "");
    require_terminal(a.allow_non_terminal, "hw calibrate", "--allow-non-terminal");
    install_hw_stop_signals();
    // A line inflated alone drives its joint to the stop: the soft limits would stop its air short.
    assemble::HardwareSession session(hw->loaded, model, {.soft_limits = false});
    session.set_stop(&hw_stop_flag());
    Operator op(session);
    const auto& cal = session.plant().calibration();
    const double to8 = kTableFull / cal.full();
    const int nv = session.valve_count();
    const auto& map = session.plant().channel_map();
    const auto count_of = [&](const MeanReadings& r, int l) {
      return r.counts[static_cast<std::size_t>(map.joints[static_cast<std::size_t>(l / 2)].pressure[static_cast<std::size_t>(l % 2)])] * to8;
    };
    fmt::print("hw calibrate pressures: {} lines vented (their zero), then each held at {} levels; read the reference gauge on the line\n"
               "and type it in psi gauge; s skips a point, q quits.\n", lines.size(), a.levels.size());
    std::vector<double> vent(static_cast<std::size_t>(nv), 0.0);
    for (int l : lines) vent[static_cast<std::size_t>(2 * l + 1)] = 1.0;  // the line's outlet
    const std::vector<double> closed(static_cast<std::size_t>(nv), 0.0);
    MeanReadings r;
    if (!session.hold(a.settle, vent) || !session.hold(0.3, closed) || !mean_readings(session, a.average, closed, r))
      throw RunError("calibration stopped: " + session.fault());
    for (int l : lines) pairs.push_back({names[static_cast<std::size_t>(l)], hardware::to4(count_of(r, l)), 0.0, 0});
    bool quit = false;
    for (int l : lines) {
      if (quit) break;
      for (double level : a.levels) {
        // Up to the level on the present calibration (a proportional loop on this line's valves
        // only), then closed: the gauge and the sensor read the same trapped air.
        const double target = cal.atmosphere() + level * kPsi;
        std::vector<double> d(static_cast<std::size_t>(nv), 0.0);
        const auto steps = std::max(1L, std::lround(a.settle / session.period()));
        for (long i = 0; i < steps; ++i) {
          const double e = (target - session.plant().line_pressures()[static_cast<std::size_t>(l)]) / 20e3;
          d[static_cast<std::size_t>(2 * l)] = std::clamp(e, 0.0, 1.0);
          d[static_cast<std::size_t>(2 * l + 1)] = std::clamp(-e, 0.0, 1.0);
          if (!session.cycle(d)) throw RunError("calibration stopped: " + session.fault());
        }
        if (!session.hold(0.3, closed) || !mean_readings(session, a.average, closed, r)) throw RunError("calibration stopped: " + session.fault());
        const double c = count_of(r, l);
        const auto v = op.ask_number(fmt::format("{} held near {:.0f} psi reads {:.1f}: reference gauge [psi]: ", names[static_cast<std::size_t>(l)], level, c), closed);
        if (!v && !session.fault().empty()) throw RunError("calibration stopped: " + session.fault());
        if (!v) { quit = true; break; }
        if (*v) pairs.push_back({names[static_cast<std::size_t>(l)], hardware::to4(c), hardware::to4(**v), 0});
      }
      std::vector<double> out = closed;
      out[static_cast<std::size_t>(2 * l + 1)] = 1.0;
      if (!session.hold(1.0, out)) throw RunError("calibration stopped: " + session.fault());
    }
    session.safe_state();
  }
  const auto fits = hardware::fit_channels(pairs, bound);
  fmt::print("pressure fits (psi gauge = m * reading + b, 8-bit counts; bound {:.2f} psi):\n", bound);
  const bool good = report_fits(fits, false, before);
  std::string content;
  if (good || a.accept_poor)
    content = hardware::pressure_calibration_csv(fits, previous, lay, fmt::format("Written by blaberus hw calibrate pressures on {} for {}", now_text(),
                                                                                    hw->loaded.scenario.name));
  write_results(a, content, pairs, "pressure line readings against a reference gauge [psi gauge]", good, !a.from.empty());
}

void add_common(CLI::App* c, CalibrateArgs& a, const char* only_help, const char* bound_help) {
  add_hw_scenario_options(c, a.scenario);
  c->add_option("-o,--out", a.out, "the calibration file to write (refused if it exists, unless --force)")->required();
  c->add_option("--from", a.from, "fit the pairs of this CSV (channel,reading,value) instead of measuring; no board is opened")->check(CLI::ExistingFile);
  c->add_option("--only", a.only, only_help);
  c->add_option("--max-residual", a.max_residual, bound_help);
  c->add_option("--settle", a.settle, "seconds a joint or line is given to settle before it is read")->capture_default_str()->check(CLI::Range(0.05, 60.0));
  c->add_option("--average", a.average, "seconds of readings averaged per point")->capture_default_str()->check(CLI::Range(0.001, 10.0));
  c->add_flag("--force", a.force, "replace an existing calibration file");
  c->add_flag("--accept-poor", a.accept_poor, "write the file even when a fit is beyond the bound (the report says which)");
  c->add_flag("--allow-non-terminal", a.allow_non_terminal, "answer from a stdin that is not a terminal (a script for someone at the robot)");
}

}  // namespace

void add_hw_calibrate(CLI::App* hw) {
  auto* c = hw->add_subcommand("calibrate", "Calibrate the joint angle sensors (table 11's b and m) or the pressure lines, at the terminal or from pairs");
  c->require_subcommand(1);
  auto angles = std::make_shared<CalibrateArgs>();
  auto* ca = c->add_subcommand("angles", "Each joint to its extremes and the middle; type the measured angles; fit b and m per joint.\n"
                                         "Example: blaberus hw calibrate angles scenarios/hardware_air_walking.yaml -o output/joint_calibration.csv --only RF.gamma");
  add_common(ca, *angles, "joints to calibrate (RF.gamma); default all", "largest residual accepted [deg] (default 2)");
  ca->callback([angles] { calibrate_angles(*angles); });
  auto pressures = std::make_shared<CalibrateArgs>();
  auto* cp = c->add_subcommand("pressures", "Lines vented (zero), then held at levels against a reference gauge; fit m and b per line.\n"
                                            "Example: blaberus hw calibrate pressures scenarios/hardware_air_walking.yaml -o output/pressure_calibration.csv --only RF.gamma");
  add_common(cp, *pressures, "lines (RF.gamma.flexor) or joints (RF.gamma: both lines) to calibrate; default all", "largest residual accepted [psi] (default 1)");
  cp->add_option("--levels", pressures->levels, "gauge pressures [psi] each line is held at for the span")->capture_default_str()->delimiter(',');
  cp->callback([pressures] { calibrate_pressures(*pressures); });
}

}  // namespace blaberus::cli
