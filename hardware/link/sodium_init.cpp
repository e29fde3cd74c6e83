#include "link/sodium_init.h"

#include <sodium.h>

#include "common/errors.h"

namespace blaberus::hardware {

void require_sodium() {
  // 0 = initialised now, 1 = already initialised, -1 = failure.
  if (sodium_init() < 0) throw RunError("libsodium could not initialise (no usable random source?)");
}

}  // namespace blaberus::hardware
