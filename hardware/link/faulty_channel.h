#pragma once
// A ByteChannel decorator that mistreats the frames sent through it, so the board emulator and
// the tests can show what the link does with a bad line: lost, corrupted, reordered and late
// frames, and frames recorded to be replayed later. Receiving passes straight through (apart
// from releasing delayed frames when they are due). Not for the controller's real-time path:
// holding and recording frames allocates.
#include <deque>
#include <memory>
#include <vector>

#include "link/byte_channel.h"

namespace blaberus::hardware {

class FaultyChannel final : public ByteChannel {
 public:
  explicit FaultyChannel(std::unique_ptr<ByteChannel> inner);

  void drop_next(int n) { drop_ += n; }        // the next n frames are lost
  void corrupt_next(int n) { corrupt_ += n; }  // the next n frames go out with one byte flipped (the CRC fails)
  void hold_next_for_reorder() { hold_ = true; }  // the next frame goes out just after the one following it
  // Every later frame goes out d late (0: none). A delayed frame leaves during a later send()
  // or receive() on this channel, so whoever owns it must keep using it (the emulator's loop does).
  void delay(std::chrono::microseconds d) { delay_ = d; }

  // Keeps a copy of every frame handed to send() (before any fault), for replay tests.
  void record(bool on) { record_ = on; }
  const std::vector<std::vector<std::uint8_t>>& recorded() const { return recorded_; }
  void clear_recorded() { recorded_.clear(); }

  // Sends bytes as they are: no fault, no record (a replay, a hand-made frame).
  void send_raw(std::span<const std::uint8_t> bytes) { inner_->send(bytes); }
  ByteChannel& inner() { return *inner_; }

  void send(std::span<const std::uint8_t> bytes) override;
  int receive(std::span<std::uint8_t> buffer, Clock::time_point deadline) override;
  std::uint64_t wrong_peer() const override { return inner_->wrong_peer(); }
  std::string describe() const override { return inner_->describe(); }

  // Byte flipped by corrupt_next: the first byte of the session id, never the magic or the
  // count, so the frame keeps its shape and fails on its CRC.
  static constexpr std::size_t kCorruptOffset = 4;

 private:
  void release_due(Clock::time_point now);
  void emit(std::span<const std::uint8_t> bytes);  // after drop/corrupt/hold: now or delayed

  std::unique_ptr<ByteChannel> inner_;
  int drop_ = 0;
  int corrupt_ = 0;
  bool hold_ = false;
  std::vector<std::uint8_t> held_;  // a frame held for reordering; empty when none
  std::chrono::microseconds delay_{0};
  std::deque<std::pair<Clock::time_point, std::vector<std::uint8_t>>> delayed_;
  bool record_ = false;
  std::vector<std::vector<std::uint8_t>> recorded_;
  std::vector<std::uint8_t> scratch_;
};

}  // namespace blaberus::hardware
