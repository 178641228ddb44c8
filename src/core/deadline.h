// The one place a time limit in seconds becomes a point on the steady clock.
#pragma once

#include <chrono>

namespace htamp {

// now + `seconds` on the steady clock, saturating at time_point::max(): the clock counts int64
// nanoseconds, so a plain addition overflows near 9.2e9 s (a limit of 1e10 s would expire at once).
// Infinite seconds give max(); NaN or negative seconds give now.
std::chrono::steady_clock::time_point deadline_after(double seconds);

}  // namespace htamp
