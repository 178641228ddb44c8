// Mixing of seeds and hash values. A stream's seed (a trial's, a restart's, a generator's) is formed
// where the stream is, from these; the constants a site adds are part of its stream's identity and fix
// the plans drawn from it.
#pragma once

#include <cstdint>

namespace htamp {

// SplitMix64's finalizer: nearby seeds (0, 1, 2, ...) into decorrelated ones.
constexpr uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// One step of an order-dependent hash over words (the boost combine, then a multiply that spreads the
// low bits): hashes of states and of quantized world views.
constexpr uint64_t hash_combine(uint64_t h, uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdULL;
}

}  // namespace htamp
