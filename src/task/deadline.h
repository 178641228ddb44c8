// A wall-clock limit that grounding and the searches check in their loops, so --timeout never hangs.
#pragma once

#include <chrono>
#include <stdexcept>

#include "core/deadline.h"

namespace htamp::task {

class TimeoutError : public std::runtime_error {
 public:
  TimeoutError() : std::runtime_error("time limit reached") {}
};

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  // No limit.
  Deadline() = default;
  explicit Deadline(double seconds) : limited_(seconds > 0), end_(deadline_after(seconds)) {}

  bool expired() const { return limited_ && Clock::now() >= end_; }
  void check() const {
    if (expired()) throw TimeoutError();
  }

 private:
  bool limited_ = false;
  Clock::time_point end_{};
};

}  // namespace htamp::task
