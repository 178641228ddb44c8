// `htamp generate clutter` (the paper's cluttered-table problems) and `htamp check PROBLEM.yaml`
// (load, validate, print a JSON summary). Bad input throws htamp::InputError: main prints it, exit 2.
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "geometry/model_paths.h"
#include "harness/witnessed_clutter.h"
#include "geometry/robot_model.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "scene/robot_check.h"
#include "scene/summary.h"
#include "motion/ompl_logging.h"
#include "plan/plan_json.h"
#include "tamp/clutter_witness.h"

namespace htamp::cli {

namespace {

struct GenerateClutterOptions {
  int objects = 15;
  uint64_t seed = 0;
  uint64_t variant = 0;
  std::string output;
  std::string witness;  // the witness plan (htamp-plan JSON), if wanted
  std::string summary;  // the witness's statistics (JSON), if wanted
};

nlohmann::json witness_summary(const tamp::WitnessedClutter& w, double seconds) {
  nlohmann::json removals = nlohmann::json::array();
  int one_arm = 0;
  for (const tamp::WitnessRemoval& r : w.witness.removals) {
    nlohmann::json free = nlohmann::json::array();
    for (int a = 0; a < 2; ++a)
      if (r.free_pick[a]) free.push_back(a == 0 ? "left" : "right");
    removals.push_back({{"object", r.object}, {"arm", r.arm == 0 ? "left" : "right"}, {"free_pick", free}});
    one_arm += r.one_arm();
  }
  return {{"problem", w.scene.problem.name},
          {"variant", w.variant},
          {"search", w.search},
          {"rejected", w.rejected},
          {"ring", w.scene.ring.size()},
          {"removals", removals},
          {"one_arm_removals", one_arm},
          {"target_arm", w.witness.target_arm == 0 ? "left" : "right"},
          {"needs_both_arms", w.witness.needs_both_arms()},
          {"actions", w.witness.actions.size()},
          {"plan_seconds", w.witness.plan.duration()},
          {"seconds", seconds}};
}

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
  clutter->add_option("--seed,-s", clutter_options->seed, "Random seed (the scene is a function of N and the seed)")
      ->transform(unsigned_decimal());
  clutter->add_option("--variant", clutter_options->variant,
                      "Start from the seed's scene of this variant (default 0: the benchmark's scene is the first with a witness)")
      ->transform(unsigned_decimal());
  clutter->add_option("-o,--output", clutter_options->output, "Write the YAML here instead of stdout");
  clutter->add_option("--witness", clutter_options->witness,
                      "Also write the scene's witness: a hybrid plan (htamp-plan JSON) that solves it in MuJoCo");
  clutter->add_option("--summary", clutter_options->summary,
                      "Write the witness's statistics (JSON: variant, removals, one-arm removals, time) here ('-': stdout)");
  clutter->callback([clutter_options, &ctx] {
    scene::ClutterParams params;
    params.objects = clutter_options->objects;
    params.seed = clutter_options->seed;
    params.variant = clutter_options->variant;
    motion::quiet_ompl_logging();
    const Stopwatch watch;
    const geometry::RobotModel model = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
    const tamp::WitnessedClutter w = tamp::generate_witnessed_clutter(params, model, harness::witnessed_clutter_options());
    const double seconds = watch.seconds();
    write_text(clutter_options->output, scene::write_problem_yaml(w.scene.problem));
    if (!clutter_options->witness.empty()) plan::write_plan_file(w.witness.plan, clutter_options->witness);
    if (!clutter_options->summary.empty()) write_text(clutter_options->summary, witness_summary(w, seconds).dump(2) + "\n");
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
