#pragma once
// The boards the hardware plant can drive, one factory per transport. The plant needs nothing
// else of the link: it calls open() on what these return and then only Board's functions.
#include <memory>

#include "link/board.h"
#include "link/link_config.h"
#include "link/link_key.h"

namespace blaberus::hardware {

// An I/O board speaking hardware/PROTOCOL.md over UDP or a serial line. outputs, inputs and
// input_bits are what the channel map expects; open() refuses a board that reports others.
// Throw InputError for an impossible configuration (bad address, channel counts out of range)
// and RunError when the socket cannot be bound or the serial device opened.
std::unique_ptr<Board> make_udp_board(const UdpConfig& config, const LinkKey& key, int outputs, int inputs, int input_bits);
std::unique_ptr<Board> make_serial_board(const SerialConfig& config, const LinkKey& key, int outputs, int inputs,
                                         int input_bits);

// A DAQ card through comedilib (nothing is opened before open()).
std::unique_ptr<Board> make_comedi_board(const ComediConfig& config);

}  // namespace blaberus::hardware
