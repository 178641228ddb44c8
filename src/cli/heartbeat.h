// A line on stderr every `period` seconds while a long command works ("htamp solve: planning, 1m30s so
// far"), so that a user (or a log) can tell a long solve or execution from a hung one. Its own thread
// prints; the work itself is not touched. Destroying it stops and joins the thread.
#pragma once

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

namespace htamp::cli {

class Heartbeat {
 public:
  // period <= 0 or out null: silent (no thread).
  Heartbeat(std::FILE* out, std::string command, double period_seconds);
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

  void stage(std::string what);  // what the next lines say the command is doing ("planning", "executing")

 private:
  void beat();

  std::FILE* out_;
  std::string command_, stage_ = "working";
  double period_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

// --heartbeat SECONDS on a long-running command (0: none).
void add_heartbeat_option(CLI::App* cmd, double& seconds);

}  // namespace htamp::cli
