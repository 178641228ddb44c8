#include "core/random.h"

#include <gtest/gtest.h>

#include <random>

#include "core/seed.h"

namespace htamp {
namespace {

// The numbers a seed gives are part of every plan: fixed here, for every standard library.
TEST(Random, FixedNumbersForASeed) {
  Random r(42);
  EXPECT_EQ(r.bits(), 13930160852258120406ull);  // std::mt19937_64(42)'s first output (fixed by the standard)
  Random u(7), c(7);
  for (int i = 0; i < 1000; ++i) {
    const double a = u.unit(), b = c.canonical();
    ASSERT_GE(a, 0.0);
    ASSERT_LT(a, 1.0);
    ASSERT_GE(b, 0.0);
    ASSERT_LT(b, 1.0);
    ASSERT_NEAR(a, b, 1e-15);  // the same draw mapped two ways differs only in its last bits
  }
  Random g(3);
  double sum = 0, sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = g.normal(1.5, 2.0);
    sum += x;
    sq += (x - 1.5) * (x - 1.5);
  }
  EXPECT_NEAR(sum / n, 1.5, 0.05);
  EXPECT_NEAR(std::sqrt(sq / n), 2.0, 0.05);
}

TEST(Random, IntegersAndChancesStayInRange) {
  Random r(9);
  int seen[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4000; ++i) {
    const int k = r.integer(2, 5);
    ASSERT_GE(k, 2);
    ASSERT_LE(k, 5);
    ++seen[k - 2];
  }
  for (int s : seen) EXPECT_GT(s, 800);
  EXPECT_FALSE(Random(1).chance(0.0));
  EXPECT_TRUE(Random(1).chance(1.0));
}

#if defined(__GLIBCXX__)
// On libstdc++, canonical() is its std::uniform_real_distribution and normal() a fresh
// std::normal_distribution, number for number: the motion layer's samples did not change when it moved
// onto this class.
TEST(Random, CanonicalMatchesLibstdcxx) {
  Random mine(123);
  std::mt19937_64 theirs(123);
  for (int i = 0; i < 100000; ++i) {
    const double lo = -1.0 - i % 7, hi = 2.5 + i % 3;
    ASSERT_EQ(mine.uniform_canonical(lo, hi), std::uniform_real_distribution<double>(lo, hi)(theirs)) << i;
  }
  for (int i = 0; i < 10000; ++i)
    ASSERT_EQ(mine.normal(0.3, 0.7), std::normal_distribution<double>(0.3, 0.7)(theirs)) << i;
}
#endif

TEST(Seed, SplitMixAndHashCombineAreFixed) {
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafull);
  EXPECT_NE(splitmix64(1), splitmix64(2));
  EXPECT_NE(hash_combine(hash_combine(0, 1), 2), hash_combine(hash_combine(0, 2), 1));  // order matters
}

}  // namespace
}  // namespace htamp
