#include "link/sodium_init.h"

#include <sodium.h>

#include "common/errors.h"

namespace blaberus::hardware {

void require_sodium() {
  // Once per process (a function-local static is initialised once, thread-safely).
  // sodium_init: 0 = initialised now, 1 = already initialised, -1 = failure.
  static const bool ok = sodium_init() >= 0;
  if (!ok) throw RunError("libsodium could not initialise (no usable random source?)");
}

}  // namespace blaberus::hardware
