// `htamp solve PROBLEM.yaml`: the HTAMP planner end to end (src/tamp). Prints the symbolic plan and the
// time breakdown; --out writes the hybrid plan (htamp-plan v1), --execute runs it in MuJoCo and prints
// the physics verdict. Exit codes (command.h): 0 solved (and, with --execute, the goal holds in physics),
// 1 no plan (or the goal failed in physics), 2 bad input, 3 time-out.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "core/error.h"
#include "geometry/model_paths.h"
#include "geometry/robot_model.h"
#include "motion/ompl_logging.h"
#include "scene/problem_yaml.h"
#include "sim/plan_json.h"
#include "sim/plan_runner.h"
#include "tamp/htamp_planner.h"

namespace htamp::cli {

void register_tamp_commands(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string problem, out;
    uint64_t seed = 1;
    double timeout = 60;
    int trials = 5;
    bool execute = false;
    bool weld = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("solve", "plan a problem with HTAMP (task and motion), optionally run it in MuJoCo");
  cmd->add_option("problem", args->problem, "problem file (YAML)")->required();
  cmd->add_option("--seed,-s", args->seed, "seed of every random choice (default 1)")->transform(unsigned_decimal());
  cmd->add_option("--timeout,-t", args->timeout, "seconds for planning (default 60; 0: none)")->check(seconds());
  cmd->add_option("--trials", args->trials, "restarts with resampled geometry (default 5)")->check(CLI::Range(1, 1000));
  cmd->add_option("--out,-o", args->out, "write the hybrid plan (JSON) here");
  cmd->add_flag("--execute", args->execute, "run the plan in MuJoCo and print the physics verdict");
  cmd->add_flag("--weld", args->weld, "with --execute: attach grasped objects by welds (diagnosis)");
  cmd->callback([args, &ctx] {
    motion::quiet_ompl_logging();
    const scene::Problem problem = scene::load_problem_file(args->problem);
    const auto robot = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
    tamp::HtampOptions o;
    o.seed = args->seed;
    o.timeout = args->timeout;
    o.max_trials = args->trials;
    const tamp::HtampResult r = tamp::solve_htamp(problem, robot, o);
    std::printf("status: %s\n", tamp::status_name(r.status));
    if (!r.message.empty()) std::printf("message: %s\n", r.message.c_str());
    std::printf("task: %d facts, %d actions; trials %d; evaluated %ld, expanded %ld, heuristic updates %ld, "
                "refused transitions %ld; cache %ld hits / %ld misses\n",
                r.facts, r.actions, r.trials, r.evaluated, r.expanded, r.heuristic_rejections, r.rejected_transitions,
                r.cache_hits, r.cache_misses);
    std::printf("time: total %.3f s = grounding %.3f + task search %.3f + geometric reasoning %.3f + motion planning %.3f\n",
                r.times.total, r.times.grounding, r.times.task, r.times.reasoning, r.times.motion);
    if (r.status != tamp::HtampResult::Status::Solved) {
      ctx.exit_code = r.status == tamp::HtampResult::Status::Timeout ? kTimeout : kNegative;
      return;
    }
    std::printf("plan (%zu actions, %.1f s of motion):\n", r.plan.size(), r.hybrid.duration());
    for (size_t i = 0; i < r.plan.size(); ++i) std::printf("  %2zu %s\n", i, r.plan[i].c_str());
    if (!args->out.empty()) sim::write_plan_file(r.hybrid, args->out);
    ctx.exit_code = kOk;
    if (args->execute) {
      sim::RunOptions ro;
      ro.execution.weld_grasps = args->weld;
      sim::PlanRunner runner(problem, ro);
      const sim::Verdict v = runner.run(r.hybrid, "htamp plan");
      std::cout << sim::verdict_to_json(v) << "\n";
      std::printf("physics verdict: %s\n", v.success() ? "success" : "failure");
      if (!v.success()) ctx.exit_code = kNegative;
    }
  });
}

}  // namespace htamp::cli
