// htamp — the command-line entry point. Subcommands are registered by one function per layer.
#include <cstdlib>
#include <iostream>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "geometry/model_paths.h"

namespace htamp::cli {
// One line per layer that has commands (definitions in cmd_<layer>.cpp).
// (registrations are appended below by each layer)
void register_pddl_commands(CLI::App&, CommandContext&);
void register_scene_commands(CLI::App& app, CommandContext& ctx);
void register_sim_commands(CLI::App&, CommandContext&);
void register_motion_commands(CLI::App&, CommandContext&);
void register_geometry_commands(CLI::App&, CommandContext&);
void register_tamp_commands(CLI::App&, CommandContext&);
void register_harness_commands(CLI::App&, CommandContext&);
}  // namespace htamp::cli

int main(int argc, char** argv) {
  using namespace htamp::cli;
  CLI::App app{"htamp: combined heuristic task and motion planning for the bimanual ABB YuMi"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "htamp 0.1");
  // The environment is read here, at the program's edge, and nowhere below.
  if (const char* dir = std::getenv("HTAMP_MODEL_DIR"); dir != nullptr && *dir != '\0') htamp::geometry::set_model_dir(dir);
  CommandContext ctx;
  for (int k = 0; k < argc; ++k) {
    std::string word = "'";
    for (const char* c = argv[k]; *c; ++c) word += *c == '\'' ? std::string("'\\''") : std::string(1, *c);
    ctx.command_line += (k ? " " : "") + word + "'";
  }
  // REGISTER-COMMANDS (each layer adds one call here)
  register_geometry_commands(app, ctx);
  register_motion_commands(app, ctx);
  register_pddl_commands(app, ctx);
  register_scene_commands(app, ctx);
  register_sim_commands(app, ctx);
  register_tamp_commands(app, ctx);
  register_harness_commands(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kBadInput;
  } catch (...) {
    return report_exception(std::current_exception(), std::cerr);
  }
  return ctx.exit_code;
}
