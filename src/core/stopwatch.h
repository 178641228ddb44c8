// The one clock of measured durations (planning times, per-component totals, progress): wall seconds
// on the steady clock. Budgets that decide answers count work, not these seconds.
#pragma once

#include <chrono>

namespace htamp {

class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;
  Stopwatch() : start_(Clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }  // since start
  void restart() { start_ = Clock::now(); }

 private:
  Clock::time_point start_;
};

// Adds the seconds of its scope to `total` when it ends.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total) {}
  ~ScopedTimer() { total_ += watch_.seconds(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& total_;
  Stopwatch watch_;
};

}  // namespace htamp
