// blaberus hw valves: the bring-up test of the channel map, with the robot hanging in the air.
// One valve at a time (every other valve closed, so an inlet and the outlet of one muscle are
// never open together; the plant's interlock would refuse it anyway), it pulses the valve, shows
// what the sensors saw (the largest line pressure and joint angle changes), and asks the operator
// what moved. The answers go to a CSV; the exit code is 0 only when every valve pulsed was
// confirmed as the map names it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "assemble/hardware_session.h"
#include "cli/commands.h"
#include "cli/hw_operator.h"
#include "cli/hw_tools.h"
#include "common/atomic_file.h"
#include "common/errors.h"

namespace blaberus::cli {
namespace {

constexpr double kPsi = 6894.757293168361;
constexpr double kDeg = 180.0 / std::numbers::pi;

// The engine valves `only` names (a valve, RF.gamma.flexor.inlet, or a joint, RF.gamma: its
// four), in engine valve order; every valve when empty.
std::vector<int> selected_valves(const seam::PlantLayout& lay, const std::vector<std::string>& only) {
  std::vector<int> out;
  if (only.empty()) {
    for (int v = 0; v < lay.valve_count(); ++v) out.push_back(v);
    return out;
  }
  for (const auto& name : only) {
    bool found = false;
    for (int v = 0; v < lay.valve_count(); ++v)
      if (lay.valve_name(v) == name || lay.joint_name(v / seam::kValvesPerJoint) == name) out.push_back(v), found = true;
    if (!found)
      throw InputError(SourceLoc{"--only"}, "", fmt::format("no valve or joint called '{}'", name), "valves are joint.muscle.valve, e.g. RF.gamma.flexor.inlet; a joint (RF.gamma) selects its four");
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void add_hw_valves(CLI::App* hw) {
  struct Args {
    HwScenarioArgs scenario;
    std::string out;
    std::vector<std::string> only;
    double pulse = 0.1, duty = 1.0, observe = 0.3;
    bool force = false, allow_non_terminal = false;
  };
  auto a = std::make_shared<Args>();
  auto* c = hw->add_subcommand("valves", "Pulse one valve at a time, show what the sensors saw, ask what moved, write the answers (robot in the air).\n"
                                         "Example: blaberus hw valves scenarios/hardware_air_walking.yaml -o output/valves.csv --only RF.gamma");
  add_hw_scenario_options(c, a->scenario);
  c->add_option("-o,--out", a->out, "CSV of the answers (output, valve, answer, what moved, the sensors' response)")->required();
  c->add_option("--only", a->only, "valves (RF.gamma.flexor.inlet) or joints (RF.gamma: its four) to test; default all, in the engine's valve order");
  c->add_option("--pulse", a->pulse, "seconds each valve is open")->capture_default_str()->check(CLI::Range(0.005, 5.0));
  c->add_option("--duty", a->duty, "PWM duty of the pulse")->capture_default_str()->check(CLI::Range(0.01, 1.0));
  c->add_option("--observe", a->observe, "seconds after the pulse, valves closed, before the sensors' response is taken")->capture_default_str()->check(CLI::Range(0.05, 10.0));
  c->add_flag("--force", a->force, "replace an existing output file");
  c->add_flag("--allow-non-terminal", a->allow_non_terminal, "answer from a stdin that is not a terminal (a script for someone watching the robot)");
  c->callback([a] {
    const auto hw = load_hw_scenario(a->scenario);
    const std::filesystem::path out(a->out);
    if (std::filesystem::exists(out) && !a->force)
      throw InputError(SourceLoc{out.string()}, "", "the answers file exists: a valve test's record is not overwritten", "another -o, or --force");
    const auto valves = selected_valves(seam::layout_of(hw->model), a->only);
    require_terminal(a->allow_non_terminal, "hw valves", "--allow-non-terminal");
    install_hw_stop_signals();
    assemble::HardwareSession session(hw->loaded, hw->model, {});
    session.set_stop(&hw_stop_flag());
    const auto& plant = session.plant();
    Operator op(session);
    const auto& lay = plant.layout();
    std::vector<double> duties(static_cast<std::size_t>(session.valve_count()), 0.0);
    const std::vector<double> closed = duties;
    std::string csv = "output,valve,answer,moved,line_change_psi,angle_change_deg,largest_other_change\n";
    int confirmed = 0, tested = 0;
    bool quit = false, lost = false;
    fmt::print("hw valves: {} valves, one at a time: {:.3f} s at duty {:.2f}, then {:.2f} s closed. Keep the robot in the air.\n", valves.size(), a->pulse,
               a->duty, a->observe);
    for (std::size_t k = 0; k < valves.size() && !quit && !lost; ++k) {
      const int v = valves[k];
      const int joint = v / seam::kValvesPerJoint, line = v / 2;
      const bool inlet = v % 2 == 0;
      const int output = plant.channel_map().output_of_valve[static_cast<std::size_t>(v)];
      std::string answer, moved;
      std::string response;
      double dp = 0, dq = 0;
      while (true) {
        MeanReadings before, after;
        if (!mean_readings(session, 0.1, closed, before)) { lost = true; break; }
        fmt::print("[{}/{}] {} (board output {}): pulse\n", k + 1, valves.size(), lay.valve_name(v), output);
        std::fill(duties.begin(), duties.end(), 0.0);
        duties[static_cast<std::size_t>(v)] = a->duty;
        if (!session.hold(a->pulse, duties) || !session.hold(std::max(0.0, a->observe - 0.1), closed) || !mean_readings(session, 0.1, closed, after)) {
          lost = true;
          break;
        }
        // What the sensors saw: this valve's own line and joint, and the largest change elsewhere.
        dp = (after.pressures[static_cast<std::size_t>(line)] - before.pressures[static_cast<std::size_t>(line)]) / kPsi;
        dq = (after.angles[static_cast<std::size_t>(joint)] - before.angles[static_cast<std::size_t>(joint)]) * kDeg;
        double other = 0;
        std::string other_name = "-";
        for (std::size_t l = 0; l < after.pressures.size(); ++l) {
          if (static_cast<int>(l) == line) continue;
          const double d = (after.pressures[l] - before.pressures[l]) / kPsi;
          if (std::abs(d) > std::abs(other)) other = d, other_name = lay.joint_name(static_cast<int>(l / 2)) + (l % 2 ? ".extensor" : ".flexor");
        }
        response = fmt::format("{} line {:+.1f} psi, {} {:+.1f} deg; largest other line: {} {:+.1f} psi", lay.joint_name(joint) + (line % 2 ? ".extensor" : ".flexor"),
                               dp, lay.joint_name(joint), dq, other_name, other);
        fmt::print("  sensors: {}\n", response);
        const auto reply = op.ask(fmt::format("  What moved? [y] {} {} as named  [n] nothing  [r] pulse again  [s] skip  [q] quit, or type what moved instead: ",
                                           lay.joint_name(joint), inlet ? "inflating" : "deflating"), closed);
        if (!reply && !session.fault().empty()) { lost = true; break; }
        if (!reply || *reply == "q") { quit = true; answer = "not tested"; break; }
        if (*reply == "r") continue;
        if (*reply == "y" || *reply == "Y") answer = "confirmed";
        else if (*reply == "n" || *reply == "N") answer = "nothing moved";
        else if (*reply == "s" || *reply == "S") answer = "skipped";
        else answer = "something else moved", moved = *reply;
        break;
      }
      if (lost || answer == "not tested") break;
      ++tested;
      confirmed += answer == "confirmed";
      csv += fmt::format("{},{},{},{},{:.2f},{:.2f},{}\n", output, lay.valve_name(v), answer, csv_cell(moved), dp, dq, csv_cell(response));
    }
    session.safe_state();
    if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());
    write_file_atomic(out, csv);
    fmt::print("hw valves: {} of {} valves tested, {} confirmed; answers in {}\n", tested, valves.size(), confirmed, out.string());
    if (lost) throw RunError("the valve test stopped: " + session.fault());
    if (confirmed != static_cast<int>(valves.size())) set_exit_code(1);
  });
}

}  // namespace blaberus::cli
