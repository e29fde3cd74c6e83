#pragma once
// A Board on a DAQ card through comedilib: analog outputs drive the valves (a duty scaled to the
// output's range), analog inputs are read one channel at a time. No frames, no session: the
// card is local, so there is nothing to authenticate or replay.
#include <vector>

#include "link/board.h"
#include "link/link_config.h"

typedef struct comedi_t_struct comedi_t;

namespace blaberus::hardware {

class ComediBoard final : public Board {
 public:
  // Checks the numbers (InputError); opens nothing.
  explicit ComediBoard(const ComediConfig& config);
  ~ComediBoard() override;
  ComediBoard(const ComediBoard&) = delete;
  ComediBoard& operator=(const ComediBoard&) = delete;

  // Opens the device and checks that both subdevices exist, are analog input / analog output,
  // have enough channels and the ranges asked for, and that the inputs fit 16 bits.
  // The timeout is not used: a local card answers at once or not at all.
  void open(std::chrono::milliseconds timeout) override;
  void send_outputs(std::span<const std::uint16_t> duties, bool estop) override;
  // Reads every input channel now: always a new scan.
  bool poll_inputs(std::span<std::uint16_t> counts, InputScan& scan) override;
  bool wait_inputs(std::span<std::uint16_t> counts, InputScan& scan, std::chrono::steady_clock::time_point deadline) override;
  void send_heartbeat() override {}

  int outputs() const override { return config_.outputs; }
  int inputs() const override { return config_.inputs; }
  int input_bits() const override { return input_bits_; }  // 0 before open
  LinkCounters counters() const override { return counters_; }
  std::string describe() const override { return "comedi " + config_.device; }

 private:
  void check_subdevice(int subdevice, int type, const char* what, int channels, int range);
  [[noreturn]] void fail(const std::string& what) const;

  ComediConfig config_;
  comedi_t* dev_ = nullptr;
  std::vector<unsigned> ao_maxdata_;  // per output channel (maxdata may differ by channel)
  int input_bits_ = 0;
  LinkCounters counters_;
};

}  // namespace blaberus::hardware
