#include "core/deadline.h"

#include <cmath>

namespace htamp {

std::chrono::steady_clock::time_point deadline_after(double seconds) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point now = Clock::now();
  if (!(seconds > 0)) return now;
  // Seconds left on the clock after now (less one, for the rounding of the conversion); beyond, saturate.
  const double room = std::chrono::duration<double>(Clock::time_point::max() - now).count();
  if (!(seconds < room - 1.0)) return Clock::time_point::max();
  return now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace htamp
