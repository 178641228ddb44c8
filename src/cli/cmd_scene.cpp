// `htamp generate clutter` (the paper's cluttered-table problems) and `htamp check PROBLEM.yaml`
// (load, validate, print a JSON summary). Bad input throws htamp::InputError: main prints it, exit 2.
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "core/error.h"
#include "geometry/model_paths.h"
#include "geometry/robot_model.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "scene/robot_check.h"
#include "scene/summary.h"

namespace htamp::cli {

namespace {

struct GenerateClutterOptions {
  int objects = 15;
  uint64_t seed = 0;
  std::string output;
};

void write_text(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    return;
  }
  std::ofstream out(path);
  if (!out) throw InputError(SourceLocation{path, 0, 0}, "cannot write the output file");
  out << text;
}

}  // namespace

void register_scene_commands(CLI::App& app, CommandContext& ctx) {
  auto* generate = app.add_subcommand("generate", "Generate a problem file (YAML) for one of the paper's problems");
  generate->require_subcommand(1);
  auto clutter_options = std::make_shared<GenerateClutterOptions>();
  auto* clutter = generate->add_subcommand(
      "clutter", "Cluttered table (paper section 8): hold the red target among N objects, side grasps only");
  clutter->add_option("--objects,-n", clutter_options->objects, "Objects around the target (15..40 in the paper)")
      ->check(CLI::Range(1, 60));
  clutter->add_option("--seed,-s", clutter_options->seed, "Random seed (the scene is a function of N and the seed)")->transform(unsigned_decimal());
  clutter->add_option("-o,--output", clutter_options->output, "Write the YAML here instead of stdout");
  clutter->callback([clutter_options, &ctx] {
    scene::ClutterParams params;
    params.objects = clutter_options->objects;
    params.seed = clutter_options->seed;
    const scene::ClutterScene s = scene::generate_clutter(params);
    write_text(clutter_options->output, scene::write_problem_yaml(s.problem));
    ctx.exit_code = kOk;
  });

  struct CheckOptions {
    std::string problem;
    bool reach = false;
  };
  auto check_options = std::make_shared<CheckOptions>();
  auto* check = app.add_subcommand(
      "check", "Load and validate a problem file (format, geometry, the robot's start against the model); print a JSON summary");
  check->add_option("problem", check_options->problem, "Problem file (YAML)")->required();
  check->add_flag("--reach", check_options->reach,
                  "Also say which arms reach each object (IK over its grasps where it stands, collisions ignored)");
  check->callback([check_options, &ctx] {
    const scene::Problem p = scene::load_problem_file(check_options->problem);
    const geometry::RobotModel model = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
    scene::validate_robot_start(model, p);
    nlohmann::json summary = scene::problem_summary(p);
    if (check_options->reach) {
      nlohmann::json reach = nlohmann::json::object();
      for (const scene::ObjectReach& r : scene::object_reach(model, p)) {
        nlohmann::json arms = nlohmann::json::array();
        if (r.left) arms.push_back("left");
        if (r.right) arms.push_back("right");
        reach[r.object] = arms;
      }
      summary["reach"] = reach;
    }
    std::cout << summary.dump(2) << "\n";
    ctx.exit_code = kOk;
  });
}

}  // namespace htamp::cli
