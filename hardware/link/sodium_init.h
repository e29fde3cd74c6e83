#pragma once
// libsodium must be initialised once before its random numbers are used (sodium_init picks the
// fastest implementations and seeds the generator). Every entry point of the link that needs
// sodium calls this; it initialises once and is safe from several threads.
namespace blaberus::hardware {

// Throws RunError when libsodium cannot initialise (no entropy source).
void require_sodium();

}  // namespace blaberus::hardware
