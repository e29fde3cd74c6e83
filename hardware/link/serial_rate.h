#pragma once
// The line rate a serial link needs (hardware/PROTOCOL.md, "serial line rate"), for validating a
// configuration before anything is opened.
#include <algorithm>
#include <cstdint>

#include "link/wire.h"

namespace blaberus::hardware {

// Bits per second a serial line must carry for one command frame (outputs duties) and one
// sensor frame (inputs counts) per loop period. The line is full duplex, so the larger frame
// sets the rate; 8N1 puts 10 bits on the line per byte (start, 8 data, stop).
constexpr std::int64_t serial_bits_per_second_needed(int outputs, int inputs, int loop_hz) {
  const auto command = wire::frame_bytes(static_cast<std::size_t>(std::max(outputs, 0)));
  const auto sensor = wire::frame_bytes(static_cast<std::size_t>(std::max(inputs, 0)));
  return static_cast<std::int64_t>(std::max(command, sensor)) * 10 * std::max(loop_hz, 0);
}

}  // namespace blaberus::hardware
