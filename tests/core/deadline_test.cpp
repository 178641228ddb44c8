#include <gtest/gtest.h>

#include <chrono>
#include <limits>

#include "core/deadline.h"

namespace htamp {
namespace {

using Clock = std::chrono::steady_clock;

TEST(DeadlineAfter, LimitsBeyondTheClocksRangeSaturateInsteadOfOverflowing) {
  // The steady clock counts int64 nanoseconds: now + 1e10 s wrapped around into the past.
  for (double s : {9.3e9, 1e10, 1e18, 1e300, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(deadline_after(s), Clock::time_point::max()) << s;
  }
}

TEST(DeadlineAfter, OrdinaryLimitsAreNowPlusTheSeconds) {
  const Clock::time_point before = Clock::now();
  const Clock::time_point d = deadline_after(60.0);
  const Clock::time_point after = Clock::now();
  EXPECT_GE(d, before + std::chrono::seconds(60));
  EXPECT_LE(d, after + std::chrono::seconds(60));
  const Clock::time_point far = deadline_after(1e9);  // 31 years: still representable
  EXPECT_LT(far, Clock::time_point::max());
  EXPECT_GT(far, before + std::chrono::hours(24 * 365 * 31));
}

TEST(DeadlineAfter, ZeroNegativeAndNanAreNow) {
  for (double s : {0.0, -1.0, -1e300, std::numeric_limits<double>::quiet_NaN()}) {
    const Clock::time_point d = deadline_after(s);
    EXPECT_LE(d, Clock::now()) << s;
  }
}

}  // namespace
}  // namespace htamp
