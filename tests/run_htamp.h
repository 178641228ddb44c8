// Runs the built htamp binary (HTAMP_BINARY, set by the test's CMake target) with arguments and returns
// its exit code and everything it printed (stdout and stderr). Shared by the CLI tests of every layer.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#ifndef HTAMP_BINARY
#error "HTAMP_BINARY must name the htamp executable"
#endif

namespace htamp::testing {

struct CommandOutcome {
  int exit_code = -1;  // -1: could not start, or killed by a signal
  std::string output;  // stdout and stderr
};

inline CommandOutcome run_htamp(const std::string& args) {
  CommandOutcome o;
  const std::string cmd = std::string(HTAMP_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return o;
  std::array<char, 4096> buf;
  while (size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) o.output.append(buf.data(), n);
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

}  // namespace htamp::testing
