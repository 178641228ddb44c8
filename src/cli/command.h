// How a layer adds its subcommands to the `htamp` executable.
//
// Each layer has one src/cli/cmd_<layer>.cpp defining `void register_<layer>_commands(CLI::App&, CommandContext&)`;
// main.cpp calls every one. A subcommand's callback stores its exit code in the context:
//   0 success, 1 a proven negative answer (no plan exists, IK has no solution, the goal failed in physics),
//   2 bad input (main prints InputError's "file:line:col: message"), 3 time-out,
//   4 internal error (any other exception; main prints its message).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace htamp::cli {

enum ExitCode : int { kOk = 0, kNegative = 1, kBadInput = 2, kTimeout = 3, kInternalError = 4 };

struct CommandContext {
  int exit_code = kOk;
  std::string command_line;  // as typed, each word shell-quoted (for records of what was run)
};

// Validators of the options that CLI11 alone reads wrongly.
// Unsigned options (seeds, counts): CLI11 converts with strtoull, which reads "-1" as 2^64 - 1 and "010" as 8;
// only decimal digits are accepted, leading zeros dropped (a transform: it rewrites the value).
inline const CLI::Validator& unsigned_decimal() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos)
          return "expected a non-negative decimal integer, got '" + s.substr(0, 40) + "'";
        s.erase(0, std::min(s.find_first_not_of('0'), s.size() - 1));  // "010" is ten, not octal eight
        return "";
      },
      "UINT");
  return v;
}

// Durations in seconds: a finite number >= 0; NaN, infinite and negative values are refused.
inline const CLI::Validator& seconds() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        double x = 0;
        if (!CLI::detail::lexical_cast(s, x) || !(x >= 0) || !std::isfinite(x))
          return "expected a finite number of seconds >= 0, got '" + s.substr(0, 40) + "'";
        return "";
      },
      "SECONDS");
  return v;
}

// The shared parent of every layer's "htamp bench <what>": whichever layer registers first creates it.
inline CLI::App* bench_command(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == "bench") return sub;
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (each prints its figures and can save them)");
  bench->require_subcommand(1);
  return bench;
}

}  // namespace htamp::cli
