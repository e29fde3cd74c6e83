#pragma once
// Scenario keys of the real robot (`hardware:`, read when `backend: hardware`): which data files
// map the I/O board's channels to joints and calibrate them, which transport reaches the board,
// the real-time loop, the safety layer's limits, and the board emulator's sensor effects.
// hardware/plant/ applies them; hardware/board/ (blaberus-board) reads the same block, so the
// emulator and the plant agree on every channel. Paths are relative to the file that names them.
#include <array>
#include <string>

#include "dsl/archive.h"
#include "dsl/quantity_types.h"

namespace blaberus::dsl {

enum class TransportKind { Udp, Serial, Comedi };
template <>
struct EnumNames<TransportKind> {
  static constexpr std::array names{std::pair{TransportKind::Udp, "udp"}, std::pair{TransportKind::Serial, "serial"},
                                    std::pair{TransportKind::Comedi, "comedi"}};
};

enum class SafeStateKind { HoldAir, Vent };
template <>
struct EnumNames<SafeStateKind> {
  static constexpr std::array names{std::pair{SafeStateKind::HoldAir, "hold_air"}, std::pair{SafeStateKind::Vent, "vent"}};
};

struct UdpTransportConfig {
  std::string peer = "127.0.0.1";  // the board's address
  int port = 47000;                // the board's port
  std::string bind = "0.0.0.0";
  int local_port = 47001;          // where this side listens (the board sends here)
  template <class A>
  void visit(A& a) {
    a.field("peer", peer, "the I/O board's IPv4 address; frames from any other address are dropped and counted");
    a.field("port", port, "the board's UDP port; frames from any other port are dropped and counted", {.min = "1", .max = "65535"});
    a.field("bind", bind, "local IPv4 address to listen on");
    a.field("local_port", local_port, "local UDP port the board sends its sensor frames to", {.min = "1", .max = "65535"});
  }
};

struct SerialTransportConfig {
  std::string device = "/dev/ttyUSB0";
  int baud = 4000000;
  template <class A>
  void visit(A& a) {
    a.field("device", device, "serial device of the I/O board");
    a.field("baud", baud, "bits per second; validate refuses a rate that cannot carry one command and one sensor frame per control period", {.min = "1200", .max = "12000000"});
  }
};

struct ComediTransportConfig {
  std::string device = "/dev/comedi0";
  int ai_subdevice = 0, ao_subdevice = 1, ai_range = 0, ao_range = 0;
  template <class A>
  void visit(A& a) {
    a.field("device", device, "comedi device of the DAQ card");
    a.field("ai_subdevice", ai_subdevice, "analog input subdevice (the A/D board: angles and pressures)", {.min = "0", .max = "63"});
    a.field("ao_subdevice", ao_subdevice, "analog output subdevice (the D/A board: valve duties)", {.min = "0", .max = "63"});
    a.field("ai_range", ai_range, "range index of the inputs (comedi_get_range)", {.min = "0", .max = "63"});
    a.field("ao_range", ao_range, "range index of the outputs", {.min = "0", .max = "63"});
  }
};

struct TransportConfig {
  TransportKind kind = TransportKind::Udp;
  std::string key_file;  // udp, serial
  Time connect_timeout = seconds(1);
  UdpTransportConfig udp;
  SerialTransportConfig serial;
  ComediTransportConfig comedi;
  template <class A>
  void visit(A& a) {
    a.field("kind", kind, "how the board is reached: udp | serial (hardware/PROTOCOL.md frames) | comedi (a DAQ card through comedilib)");
    a.field("key_file", key_file, "udp, serial: the link's shared key (64 hex characters, readable only by its owner: chmod 600); `blaberus hw keygen FILE` writes one");
    a.field("connect_timeout", connect_timeout, "how long the start waits for the board's answer", {.min = "10 ms", .max = "60 s"});
    a.field("udp", udp, "udp: addresses and ports");
    a.field("serial", serial, "serial: device and baud rate");
    a.field("comedi", comedi, "comedi: device, subdevices and ranges");
  }
};

struct AngleFusionConfig {
  Angle disagreement = degrees(6);
  template <class A>
  void visit(A& a) {
    a.field("disagreement", disagreement, "the two angle channels of a joint (one flexible sensor on each side) are averaged; beyond this difference the joint's disagreement flag is raised", {.min = "0.1 deg", .max = "90 deg"});
  }
};

struct SafetyConfig {
  Time watchdog = seconds(0.05);
  Angle soft_limit_margin = degrees(3);
  Pressure max_line_pressure = psi(88);  // gauge
  Frequency max_duty_rate{200};         // full swings per second
  Time saturated_for = seconds(0.05);
  Time stuck_for = seconds(0.5);
  int stuck_partner_counts = 8;
  template <class A>
  void visit(A& a) {
    a.field("watchdog", watchdog, "no valid sensor frame for this long: safe state and stop", {.min = "2 ms", .max = "5 s"});
    a.field("soft_limit_margin", soft_limit_margin, "beyond the active ROM by more than this, the inlet of the muscle that drives the joint further out is held closed", {.min = "0 deg", .max = "45 deg"});
    a.field("max_line_pressure", max_line_pressure, "gauge; a line reading above it has its inlet held closed", {.min = "1 psi", .max = "150 psi"});
    a.field("max_duty_rate", max_duty_rate, "largest change of a valve duty per second (in whole 0..1 swings per second)", {.min = "1 Hz", .max = "100 kHz"});
    a.field("saturated_for", saturated_for, "an angle channel at its lowest or highest count, or a pressure channel at 0, for this long is implausible (disconnected, shorted): safe state and stop", {.min = "1 ms", .max = "10 s"});
    a.field("stuck_for", stuck_for, "an angle channel that has not changed for this long while its partner on the other side of the joint moved by stuck_partner_counts is stuck: safe state and stop", {.min = "10 ms", .max = "60 s"});
    a.field("stuck_partner_counts", stuck_partner_counts, "see stuck_for", {.min = "2", .max = "255"});
  }
};

struct RealtimeConfig {
  bool fifo = true;
  int priority = 80;
  bool lock_memory = true;
  template <class A>
  void visit(A& a) {
    a.field("fifo", fifo, "run the loop thread under SCHED_FIFO when permitted (a warning and normal scheduling when not)");
    a.field("priority", priority, "SCHED_FIFO priority", {.min = "1", .max = "99"});
    a.field("lock_memory", lock_memory, "mlockall(MCL_CURRENT | MCL_FUTURE) when permitted, so no page fault stalls the loop");
  }
};

// What blaberus-board puts between its simulated plant and the wire (seed 8.1.1: the flexible
// sensors are non-linear near their ends and the rubber mounts show hysteresis).
struct EmulatorConfig {
  Angle hysteresis = degrees(0);
  Angle end_nonlinearity = degrees(0);
  Time board_watchdog = seconds(0.1);
  template <class A>
  void visit(A& a) {
    a.field("hysteresis", hysteresis, "half width of each flexible sensor's backlash band: the reading lags the joint by up to this much when the motion reverses", {.min = "0 deg", .max = "20 deg"});
    a.field("end_nonlinearity", end_nonlinearity, "how far a flexible sensor under-reads at the ends of its span (quadratic in the distance from mid span)", {.min = "0 deg", .max = "20 deg"});
    a.field("board_watchdog", board_watchdog, "the emulated board's own watchdog: no valid command for this long puts its valves in the safe state", {.min = "2 ms", .max = "10 s"});
  }
};

// The air at the start and the normal end of a run (the robot rests vented): each line's demand
// moves in a straight line from what the line reads to its target, the precharge of the start pose
// from the inverse statics (walking.initial.precharge) going up and the atmosphere going down, and
// a pressure loop on the measured line pressure follows it. A fault or a signal skips the way down:
// the safe state acts at once.
struct PressurisationConfig {
  bool ramp = true;
  Time up = seconds(2);
  Time down = seconds(2);
  Q<Dim{-1, 1, -3, 0}> max_rate{250e3};  // Pa/s
  Pressure band{20e3};
  Pressure tolerance{20e3};
  template <class A>
  void visit(A& a) {
    a.field("ramp", ramp, "bring the air up before the controller starts and down after a normal end (false: start as the lines are, end in the safe state at once)");
    a.field("up", up, "time for every line's demand to rise from what it reads to the start pose's precharge", {.min = "0.01 s", .max = "600 s"});
    a.field("down", down, "time for every line's demand to fall to the atmosphere after a normal end", {.min = "0.01 s", .max = "600 s"});
    a.field("max_rate", max_rate, "no line's demand changes faster than this; a line whose ramp would be steeper takes longer", {.min = "1 kPa/s", .max = "10000 kPa/s"});
    a.field("band", band, "pressure error at which the loop opens a valve fully (proportional below it)", {.min = "1 kPa", .max = "500 kPa"});
    a.field("tolerance", tolerance, "a line further than this from its target when its ramp ends is reported (the run goes on; the report and walking_metrics.json say which)", {.min = "1 kPa", .max = "500 kPa"});
  }
};

struct HardwareConfig {
  std::string channel_map;           // required with backend: hardware
  std::string pressure_calibration;  // required with backend: hardware
  SafeStateKind safe_state = SafeStateKind::HoldAir;
  bool dry_run = false;
  TransportConfig transport;
  AngleFusionConfig fusion;
  SafetyConfig safety;
  RealtimeConfig realtime;
  EmulatorConfig emulator;
  PressurisationConfig pressurisation;
  template <class A>
  void visit(A& a) {
    a.field("channel_map", channel_map, "CSV: which board channel is which joint, valve, angle sensor side or pressure line (hardware/README.md)");
    a.field("pressure_calibration", pressure_calibration, "CSV: per pressure line p = m * reading + b, psi gauge (the seed's rig line 0.3712 x - 6.9159)");
    a.field("safe_state", safe_state, "what a fault, a signal, an estop and the end of a run leave the valves in: hold_air (every valve closed, the robot holds its posture) | vent (outlets open)");
    a.field("dry_run", dry_run, "run the whole loop and log what would be sent, with every output held closed (also --dry-run)");
    a.field("transport", transport, "how the board is reached");
    a.field("fusion", fusion, "how a joint's two angle channels are combined");
    a.field("safety", safety, "the safety layer below every controller: watchdog, limits, sensor plausibility");
    a.field("realtime", realtime, "the loop's scheduling");
    a.field("pressurisation", pressurisation, "the air ramps at the start and the normal end of a run");
    a.field("emulator", emulator, "blaberus-board (the pneumatic Bullet plant of dynamics: behind an emulated board): its sensor effects and its own watchdog");
  }
};

}  // namespace blaberus::dsl
