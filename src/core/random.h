// The project's one random source. std::mt19937_64's output sequence is fixed by the C++ standard, but
// the mappings of std::uniform_real_distribution and std::normal_distribution are not (libstdc++, libc++
// and MSVC differ), so every mapping from raw bits to numbers is written out here: the same seed gives the
// same numbers, and so the same scenes and plans, with every compiler and standard library.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace htamp {

class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}

  uint64_t bits() { return engine_(); }

  // [0, 1) from the top 53 bits of one draw: the generators', IK restarts' and the scripted motions'.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(unit() * (hi - lo + 1)); }  // [lo, hi]
  bool chance(double p) { return unit() < p; }

  // [0, 1) from all 64 bits of one draw, rounded to a double and kept below 1: the formula of libstdc++'s
  // std::generate_canonical<double, 53>. The motion and collision layers drew their samples through
  // std::uniform_real_distribution before this class existed; this mapping keeps those samples (and every
  // motion plan) what they were on libstdc++ and makes them the same everywhere else.
  double canonical() {
    const double u = static_cast<double>(engine_()) * 0x1.0p-64;
    return u < 1.0 ? u : std::nextafter(1.0, 0.0);
  }
  double uniform_canonical(double lo, double hi) { return canonical() * (hi - lo) + lo; }

  // Normal by Marsaglia's polar method on canonical() draws, the second value of each accepted pair
  // (libstdc++'s std::normal_distribution as a fresh object draws it).
  double normal(double mean, double std_dev) {
    double x = 0, y = 0, r2 = 0;
    do {
      x = 2.0 * canonical() - 1.0;
      y = 2.0 * canonical() - 1.0;
      r2 = x * x + y * y;
    } while (r2 > 1.0 || r2 == 0.0);
    return y * std::sqrt(-2 * std::log(r2) / r2) * std_dev + mean;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace htamp
