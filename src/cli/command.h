// How a layer adds its subcommands to the `htamp` executable.
//
// Each layer has one src/cli/cmd_<layer>.cpp defining `void register_<layer>_commands(CLI::App&, CommandContext&)`;
// main.cpp calls every one. A subcommand's callback stores its exit code in the context:
//   0 success, 1 a proven negative answer (no plan exists, IK has no solution, the goal failed in physics),
//   2 bad input (main prints InputError's "file:line:col: message"), 3 time-out.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace htamp::cli {

enum ExitCode : int { kOk = 0, kNegative = 1, kBadInput = 2, kTimeout = 3 };

struct CommandContext {
  int exit_code = kOk;
  std::string command_line;  // as typed, each word shell-quoted (for records of what was run)
};

// The shared parent of every layer's "htamp bench <what>": whichever layer registers first creates it.
inline CLI::App* bench_command(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == "bench") return sub;
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (each prints its figures and can save them)");
  bench->require_subcommand(1);
  return bench;
}

}  // namespace htamp::cli
