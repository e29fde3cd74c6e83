#include "link/comedi_board.h"

#include <comedilib.h>

#include <bit>
#include <fmt/format.h>
#include <stdexcept>

#include "common/errors.h"
#include "link/board_factory.h"

namespace blaberus::hardware {

ComediBoard::ComediBoard(const ComediConfig& config) : config_(config) {
  if (config.inputs < 1 || config.outputs < 1)
    throw InputError(fmt::format("comedi {}: {} inputs and {} outputs; a board has at least one of each", config.device,
                                 config.inputs, config.outputs));
  if (config.ai_subdevice < 0 || config.ao_subdevice < 0 || config.ai_range < 0 || config.ao_range < 0)
    throw InputError(fmt::format("comedi {}: subdevice and range numbers are 0 or more", config.device));
}

ComediBoard::~ComediBoard() {
  if (dev_ != nullptr) comedi_close(dev_);
}

void ComediBoard::fail(const std::string& what) const {
  throw RunError(fmt::format("comedi {}: {}: {}", config_.device, what, comedi_strerror(comedi_errno())));
}

void ComediBoard::check_subdevice(int subdevice, int type, const char* what, int channels, int range) {
  const auto sub = static_cast<unsigned>(subdevice);
  const int n_sub = comedi_get_n_subdevices(dev_);
  if (subdevice >= n_sub)
    throw RunError(fmt::format("comedi {}: there is no subdevice {} for the {} (the card has {})", config_.device, subdevice,
                               what, n_sub));
  const int t = comedi_get_subdevice_type(dev_, sub);
  if (t != type)
    throw RunError(fmt::format("comedi {}: subdevice {} is not the card's {} (its type is {}); check ai_subdevice and ao_subdevice",
                               config_.device, subdevice, what, t));
  const int n = comedi_get_n_channels(dev_, sub);
  if (n < channels)
    throw RunError(fmt::format("comedi {}: the {} (subdevice {}) has {} channels, {} are configured", config_.device, what,
                               subdevice, n, channels));
  if (comedi_get_n_ranges(dev_, sub, 0) <= range)
    throw RunError(fmt::format("comedi {}: the {} (subdevice {}) has no range {}", config_.device, what, subdevice, range));
}

void ComediBoard::open(std::chrono::milliseconds /*timeout*/) {
  if (dev_ != nullptr) return;
  dev_ = comedi_open(config_.device.c_str());
  if (dev_ == nullptr)
    throw RunError(fmt::format("cannot open {}: {}; is the comedi driver loaded and the card configured (comedi_config)?",
                               config_.device, comedi_strerror(comedi_errno())));
  try {
    check_subdevice(config_.ai_subdevice, COMEDI_SUBD_AI, "analog input", config_.inputs, config_.ai_range);
    check_subdevice(config_.ao_subdevice, COMEDI_SUBD_AO, "analog output", config_.outputs, config_.ao_range);
    const auto ai = static_cast<unsigned>(config_.ai_subdevice);
    const lsampl_t ai_max = comedi_get_maxdata(dev_, ai, 0);
    for (int c = 1; c < config_.inputs; ++c)
      if (comedi_get_maxdata(dev_, ai, static_cast<unsigned>(c)) != ai_max)
        throw RunError(fmt::format("comedi {}: the analog inputs differ in resolution; one input_bits cannot describe them",
                                   config_.device));
    if (ai_max == 0 || ai_max > 0xFFFF)
      throw RunError(fmt::format("comedi {}: analog input maxdata {} does not fit 16-bit counts", config_.device, ai_max));
    input_bits_ = std::bit_width(ai_max);  // log2(maxdata + 1) for the usual 2^bits - 1
    ao_maxdata_.resize(static_cast<std::size_t>(config_.outputs));
    for (int c = 0; c < config_.outputs; ++c)
      ao_maxdata_[static_cast<std::size_t>(c)] =
          comedi_get_maxdata(dev_, static_cast<unsigned>(config_.ao_subdevice), static_cast<unsigned>(c));
  } catch (...) {
    comedi_close(dev_);
    dev_ = nullptr;
    throw;
  }
}

void ComediBoard::send_outputs(std::span<const std::uint16_t> duties, bool estop) {
  if (dev_ == nullptr) throw std::logic_error("comedi: send_outputs before open()");
  if (duties.size() != ao_maxdata_.size())
    throw std::invalid_argument(fmt::format("comedi: {} duties given, the board has {} outputs", duties.size(), ao_maxdata_.size()));
  const auto sub = static_cast<unsigned>(config_.ao_subdevice);
  for (std::size_t c = 0; c < duties.size(); ++c) {
    // The card has no safe state of its own: estop is all valves closed.
    const std::uint64_t duty = estop ? 0 : duties[c];
    const auto value = static_cast<lsampl_t>((duty * ao_maxdata_[c] + kDutyFull / 2) / kDutyFull);
    if (comedi_data_write(dev_, sub, static_cast<unsigned>(c), static_cast<unsigned>(config_.ao_range), AREF_GROUND, value) < 0)
      fail(fmt::format("cannot write analog output {}", c));
  }
  ++counters_.sent;
}

bool ComediBoard::poll_inputs(std::span<std::uint16_t> counts, InputScan& scan) {
  if (dev_ == nullptr) throw std::logic_error("comedi: poll_inputs before open()");
  if (counts.size() != static_cast<std::size_t>(config_.inputs))
    throw std::invalid_argument(fmt::format("comedi: {} counts asked for, the board has {} inputs", counts.size(), config_.inputs));
  const auto sub = static_cast<unsigned>(config_.ai_subdevice);
  for (std::size_t c = 0; c < counts.size(); ++c) {
    lsampl_t v = 0;
    if (comedi_data_read(dev_, sub, static_cast<unsigned>(c), static_cast<unsigned>(config_.ai_range), AREF_GROUND, &v) < 0)
      fail(fmt::format("cannot read analog input {}", c));
    counts[c] = static_cast<std::uint16_t>(v);
  }
  ++counters_.received;
  ++counters_.accepted;
  scan = InputScan{counters_.received, 0};
  return true;
}

bool ComediBoard::wait_inputs(std::span<std::uint16_t> counts, InputScan& scan, std::chrono::steady_clock::time_point /*deadline*/) {
  return poll_inputs(counts, scan);
}

std::unique_ptr<Board> make_comedi_board(const ComediConfig& config) { return std::make_unique<ComediBoard>(config); }

}  // namespace blaberus::hardware
