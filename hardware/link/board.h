#pragma once
// What the hardware plant needs from an I/O board, whatever carries its channels: the outputs
// (valve PWM duties, one per output channel) go out, the inputs (raw ADC counts, one per input
// channel) come in. Three transports implement it: comedi (DAQ cards through comedilib), udp and
// serial (an I/O board speaking hardware/PROTOCOL.md, authenticated). The plant never sees
// frames, sockets or devices, only channels.
//
// Channel numbers are the board's own (0..outputs-1, 0..inputs-1); which joint, muscle and
// valve a channel is belongs to the channel map (hardware/plant/channel_map.h), not here.
#include <chrono>
#include <cstdint>
#include <span>
#include <string>

namespace blaberus::hardware {

// A duty cycle on the wire: 0 = closed all period, kDutyFull = open all period.
inline constexpr std::uint16_t kDutyFull = 65535;

// What a link dropped and why, counted from open(); never reset during a run. Every frame that
// arrives is counted once, as accepted or under the first reason it was refused.
struct LinkCounters {
  std::uint64_t sent = 0;           // frames (or comedi scans) sent
  std::uint64_t received = 0;       // frames (datagrams, serial candidates) that arrived
  std::uint64_t accepted = 0;       // of those, valid and applied
  std::uint64_t wrong_peer = 0;     // udp: from another address or port than the configured peer
  std::uint64_t malformed = 0;      // too short, bad magic, a length that does not fit
  std::uint64_t bad_version = 0;    // another protocol version
  std::uint64_t bad_crc = 0;        // CRC-32 mismatch (corrupted on the way)
  std::uint64_t bad_mac = 0;        // CRC fine but the MAC does not verify (not from a key holder)
  std::uint64_t stale_session = 0;  // a valid frame of an earlier session (replayed after a restart)
  std::uint64_t replayed = 0;       // a sequence number at or below the last accepted one
  std::uint64_t superseded = 0;     // valid sensor frames replaced by a newer one before the plant read them
  std::uint64_t heartbeats = 0;     // heartbeat frames accepted
  std::uint64_t dropped() const { return wrong_peer + malformed + bad_version + bad_crc + bad_mac + stale_session + replayed; }
};

// The newest sensor scan a board reported.
struct InputScan {
  std::uint64_t sequence = 0;  // the frame's sequence number (comedi: scan count)
  std::uint16_t status = 0;    // the board's status bits (PROTOCOL.md, "sensor frame"); 0 for comedi
};

class Board {
 public:
  virtual ~Board() = default;

  // Opens the transport and, for the framed transports, agrees a session with the board
  // (PROTOCOL.md, "session"). Throws InputError for a configuration that cannot work and
  // RunError with a clear sentence when the device or board is not there ("cannot open
  // /dev/comedi0: No such file or directory; is the comedi driver loaded and the card
  // configured (comedi_config)?", "no answer from the board at 127.0.0.1:47000 within 1 s").
  // Never fails later for a reason it could have found here.
  virtual void open(std::chrono::milliseconds timeout) = 0;

  // Sends one command: duties per output channel (size outputs()). `estop` asks the board itself
  // to go to its safe state. Never blocks on the network for longer than a non-blocking send.
  virtual void send_outputs(std::span<const std::uint16_t> duties, bool estop) = 0;

  // Takes every frame that has arrived (without waiting), keeps the newest valid sensor scan and
  // copies its counts into `counts` (size inputs()). True when a scan newer than the last one
  // returned arrived. Invalid frames are counted and dropped, never returned.
  virtual bool poll_inputs(std::span<std::uint16_t> counts, InputScan& scan) = 0;

  // Waits until something arrives or `deadline` passes (steady clock), then acts as poll_inputs.
  virtual bool wait_inputs(std::span<std::uint16_t> counts, InputScan& scan, std::chrono::steady_clock::time_point deadline) = 0;

  // A heartbeat frame when no command is due (framed transports; comedi: nothing).
  virtual void send_heartbeat() = 0;

  virtual int outputs() const = 0;
  virtual int inputs() const = 0;
  virtual int input_bits() const = 0;  // ADC resolution: counts are 0 .. 2^bits - 1
  virtual LinkCounters counters() const = 0;
  virtual std::string describe() const = 0;  // "udp 127.0.0.1:47000", "comedi /dev/comedi0"
};

}  // namespace blaberus::hardware
