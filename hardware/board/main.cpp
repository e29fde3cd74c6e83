// blaberus-board: Robot V's I/O board, emulated, with the scenario's pneumatic Bullet plant behind
// it, so the whole hardware path (backend: hardware) runs on one machine over loopback or a
// pseudo-terminal. hardware/README.md says how to run it beside `blaberus run`.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "board/emulator.h"
#include "link/pty_pair.h"
#include "link/serial_channel.h"
#include "common/atomic_file.h"
#include "common/errors.h"
#include "dsl/scenario.h"
#include "link/udp_channel.h"
#include "tasks/task.h"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop(int) { g_stop = true; }

struct Args {
  std::string scenario;
  std::vector<std::string> sets, faults;
  std::string transport, pty, controller = "127.0.0.1", clock = "wall", summary, truth;
  double duration = 0;
};

int serve(const Args& a) {
  using namespace blaberus;
  std::vector<dsl::Override> overrides;
  for (const auto& s : a.sets) overrides.push_back(dsl::parse_override(s));
  if (!a.transport.empty()) overrides.push_back(dsl::parse_override("hardware.transport.kind=" + a.transport));
  const auto loaded = dsl::load_scenario(a.scenario, overrides);
  const auto model = tasks::compile_and_validate(loaded);
  const auto& t = loaded.scenario.hardware.transport;
  std::unique_ptr<hardware::ByteChannel> channel;
  std::unique_ptr<hardware::PtyPair> pty;
  std::string where;
  if (t.kind == dsl::TransportKind::Udp) {
    // The board's side: it listens where the controller sends (peer:port) and answers the
    // controller at local_port.
    hardware::UdpConfig u;
    u.local_address = t.udp.peer;
    u.local_port = t.udp.port;
    u.peer_address = a.controller;
    u.peer_port = t.udp.local_port;
    channel = std::make_unique<hardware::UdpChannel>(u);
    where = fmt::format("udp {}:{} (controller {}:{})", t.udp.peer, t.udp.port, a.controller, t.udp.local_port);
  } else if (t.kind == dsl::TransportKind::Serial) {
    if (a.pty.empty()) throw InputError(SourceLoc{"<command line>"}, "--pty", "the serial board emulator needs --pty PATH", "--pty " + t.serial.device);
    // A pseudo-terminal stands in for the cable: the board talks on its master side and the
    // controller opens the slave, reached through a link at --pty.
    pty = std::make_unique<hardware::PtyPair>();
    std::filesystem::remove(a.pty);
    std::filesystem::create_symlink(pty->slave_path(), a.pty);
    channel = std::make_unique<hardware::SerialChannel>(pty->master_fd(), "pty " + pty->slave_path());
    where = fmt::format("serial {} -> {} (a pseudo-terminal)", a.pty, pty->slave_path());
  } else {
    throw InputError(dsl::source_of(loaded, "hardware.transport.kind"), "hardware.transport.kind", "the board emulator speaks udp or serial, not comedi",
                     "--transport udp");
  }
  hardware::EmulatorOptions o;
  o.lockstep = a.clock == "commands";
  o.duration = a.duration;
  o.faults = a.faults;
  o.truth = a.truth;
  hardware::BoardEmulator board(loaded, model, std::move(channel), o);
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
  fmt::print("blaberus-board: ready on {}, {} clock\n", where, a.clock);
  std::fflush(stdout);
  const int code = board.run(g_stop);
  const auto summary = board.summary();
  if (!a.summary.empty()) write_file_atomic(a.summary, summary.dump(2) + "\n");
  fmt::print("blaberus-board: stopped after {} commands, {:.3f} s of plant time\n", summary["commands"].get<std::uint64_t>(),
             summary["plant_seconds"].get<double>());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"blaberus-board: an emulated Robot V I/O board with the scenario's simulated robot behind it"};
  Args a;
  app.add_option("scenario", a.scenario, "the scenario the controller runs (its hardware: block and its robot)")->required()->check(CLI::ExistingFile);
  app.add_option("--set", a.sets, "override a key of the scenario, as blaberus run --set");
  app.add_option("--transport", a.transport, "udp | serial (default: hardware.transport.kind)")->check(CLI::IsMember({"udp", "serial"}));
  app.add_option("--pty", a.pty, "serial: make a pseudo-terminal and link its controller end here (name this path in hardware.transport.serial.device)");
  app.add_option("--controller", a.controller, "udp: the controller's address")->capture_default_str();
  app.add_option("--clock", a.clock, "wall: the plant keeps wall-clock time; commands: one control period per command frame")
      ->check(CLI::IsMember({"wall", "commands"}))->capture_default_str();
  app.add_option("--duration", a.duration, "stop after this much run time [s] (0: until SIGINT or SIGTERM)")->check(CLI::Range(0.0, 1e6));
  app.add_option("--fault", a.faults, "inject a fault: KIND@SECONDS[:ARG] (drop, corrupt, reorder, replay, delay, silence, exit, stuck, estop; hardware/README.md)");
  app.add_option("--truth", a.truth, "keep this CSV file (a header and one row, rewritten every 20 ms) at the emulated robot's true joint angles [deg] and line pressures [psi gauge]: the protractor and reference gauge of hw calibrate");
  app.add_option("--summary", a.summary, "write the board's counters and the faults it injected to this JSON file at the end");
  try {
    app.parse(argc, argv);
    return serve(a);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const blaberus::InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const blaberus::RunError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}
