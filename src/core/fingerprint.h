// A stable fingerprint of a text: "fnv1a64:" and the 16 hex digits of its 64-bit FNV-1a hash. Used to tie
// a plan to the problem it was made for, and to show that equal seeds give equal plans.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace htamp {

inline std::string fnv1a64_fingerprint(std::string_view text) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a 64-bit offset basis and prime (Fowler, Noll, Vo)
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[32];
  std::snprintf(out, sizeof(out), "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace htamp
