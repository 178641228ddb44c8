// Platform-independent seeded random numbers for the generators. std::mt19937_64's output sequence is fixed
// by the standard, but std::uniform_real_distribution's mapping is not, so the mapping is done here: the
// same seed gives the same scene with every compiler and library.
#pragma once

#include <cstdint>
#include <random>

namespace htamp::scene {

class SeededRandom {
 public:
  explicit SeededRandom(uint64_t seed) : engine_(seed) {}

  double uniform() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) {  // [lo, hi]
    return lo + static_cast<int>(uniform() * (hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace htamp::scene
