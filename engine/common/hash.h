#pragma once
// A stable 64-bit content hash (FNV-1a). Used for model fingerprints: the same bytes give the
// same hash on every machine and build, unlike std::hash.
#include <cstdint>
#include <string>
#include <string_view>

namespace blaberus {

class Fnv1a64 {
 public:
  void add(std::string_view bytes);
  void add(double v);  // by its exact bit pattern, so a changed last digit changes the hash
  std::uint64_t value() const { return h_; }
  std::string hex() const;

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace blaberus
