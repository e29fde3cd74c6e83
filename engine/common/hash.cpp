#include "common/hash.h"

#include <bit>
#include <fmt/format.h>

namespace blaberus {

void Fnv1a64::add(std::string_view bytes) {
  for (unsigned char c : bytes) {
    h_ ^= c;
    h_ *= 1099511628211ull;
  }
}

void Fnv1a64::add(double v) {
  if (v == 0.0) v = 0.0;  // -0.0 and 0.0 are the same geometry
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) {
    h_ ^= (bits >> (8 * i)) & 0xffu;
    h_ *= 1099511628211ull;
  }
}

std::string Fnv1a64::hex() const { return fmt::format("{:016x}", h_); }

}  // namespace blaberus
