#pragma once
// The fixed layout of a protocol-1 frame (hardware/PROTOCOL.md, "wire format"): sizes, offsets
// and flag bits only, so that code sizing buffers or checking a serial baud rate needs nothing
// else (no crypto, no I/O).
#include <cstddef>
#include <cstdint>

namespace blaberus::hardware::wire {

inline constexpr std::uint8_t kMagic0 = 0x52;  // 'R'
inline constexpr std::uint8_t kMagic1 = 0x56;  // 'V'
inline constexpr std::uint8_t kVersion = 1;

// Header: magic(2) version(1) type(1) session(8) sequence(4) flags(2) count(2) reserved(4).
// The reserved u32 (zero; a frame with another value is refused) pads the header to 24 bytes,
// so the payload starts 8-byte aligned and a later version can use it.
inline constexpr std::size_t kOffsetVersion = 2;
inline constexpr std::size_t kOffsetType = 3;
inline constexpr std::size_t kOffsetSession = 4;
inline constexpr std::size_t kOffsetSequence = 12;
inline constexpr std::size_t kOffsetFlags = 16;
inline constexpr std::size_t kOffsetCount = 18;
inline constexpr std::size_t kOffsetReserved = 20;
inline constexpr std::size_t kHeaderBytes = 24;

inline constexpr std::size_t kCrcBytes = 4;   // zlib crc32 over header + payload
inline constexpr std::size_t kMacBytes = 32;  // HMAC-SHA512-256 over header + payload + CRC

// The most u16 values one frame may carry: bounds every buffer and the serial resync.
inline constexpr std::size_t kMaxValues = 256;

constexpr std::size_t frame_bytes(std::size_t values) { return kHeaderBytes + 2 * values + kCrcBytes + kMacBytes; }
inline constexpr std::size_t kMaxFrameBytes = frame_bytes(kMaxValues);

// Payload sizes of the handshake frames, in u16 values.
inline constexpr std::size_t kNonceBytes = 16;
inline constexpr std::size_t kNonceValues = kNonceBytes / 2;
inline constexpr std::size_t kHelloValues = kNonceValues;               // client nonce
inline constexpr std::size_t kWelcomeValues = 2 * kNonceValues + 3;     // both nonces, outputs, inputs, input_bits

// Flag bits.
inline constexpr std::uint16_t kCommandEstop = 1u << 0;          // command: go to the safe state now
inline constexpr std::uint16_t kStatusSafeState = 1u << 0;       // sensor: the board's outputs are in the safe state
inline constexpr std::uint16_t kStatusWatchdogTripped = 1u << 1; // sensor: no valid command for the board's timeout
inline constexpr std::uint16_t kStatusEstop = 1u << 2;           // sensor: the board's emergency stop input is pressed

}  // namespace blaberus::hardware::wire
