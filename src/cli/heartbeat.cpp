#include "cli/heartbeat.h"

#include <chrono>

#include "harness/progress.h"

namespace htamp::cli {

Heartbeat::Heartbeat(std::FILE* out, std::string command, double period_seconds)
    : out_(out), command_(std::move(command)), period_(period_seconds) {
  if (out_ && period_ > 0) thread_ = std::thread([this] { beat(); });
}

Heartbeat::~Heartbeat() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Heartbeat::stage(std::string what) {
  std::lock_guard<std::mutex> lock(mutex_);
  stage_ = std::move(what);
}

void Heartbeat::beat() {
  const auto start = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  for (int k = 1;; ++k) {
    const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(k * period_));
    if (wake_.wait_until(lock, due, [this] { return stop_; })) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(out_, "%s: %s, %s so far\n", command_.c_str(), stage_.c_str(), harness::SweepProgress::clock(elapsed).c_str());
    std::fflush(out_);
  }
}

void add_heartbeat_option(CLI::App* cmd, double& seconds) {
  cmd->add_option("--heartbeat", seconds, "seconds between the lines on stderr saying the command still works (default 30; 0: none)")
      ->check(CLI::Range(0.0, 1e6));
}

}  // namespace htamp::cli
