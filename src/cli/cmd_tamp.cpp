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
#include "baselines/ap2_kpiece.h"

namespace htamp::cli {
namespace {

// Runs the plan in MuJoCo, prints the verdict; true when it succeeds.
bool execute_and_judge(const scene::Problem& problem, const sim::HybridPlan& plan, const std::string& label,
                       const sim::VerdictThresholds& thresholds, bool weld) {
  sim::RunOptions ro;
  ro.execution.weld_grasps = weld;
  ro.thresholds = thresholds;
  sim::PlanRunner runner(problem, ro);
  const sim::Verdict v = runner.run(plan, label);
  std::cout << sim::verdict_to_json(v) << "\n";
  std::printf("physics verdict: %s\n", v.success() ? "success" : "failure");
  return v.success();
}

}  // namespace

void register_tamp_commands(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string problem, out;
    uint64_t seed = 1;
    double timeout = 60;
    int trials = 5;
    bool execute = false;
    bool weld = false;
    std::string planner = "htamp";
    long propagations = 60000;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("solve", "plan a problem with HTAMP (task and motion), optionally run it in MuJoCo");
  cmd->add_option("problem", args->problem, "problem file (YAML)")->required();
  cmd->add_option("--seed,-s", args->seed, "seed of every random choice (default 1)");
  cmd->add_option("--timeout,-t", args->timeout, "seconds for planning (default 60; 0: none)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--trials", args->trials, "restarts with resampled geometry (default 5)")->check(CLI::Range(1, 1000));
  cmd->add_option("--out,-o", args->out, "write the hybrid plan (JSON) here");
  cmd->add_flag("--execute", args->execute, "run the plan in MuJoCo and print the physics verdict");
  cmd->add_flag("--weld", args->weld, "with --execute: attach grasped objects by welds (diagnosis)");
  cmd->add_option("--planner", args->planner, "htamp (default), ap2 (KPIECE over MuJoCo states)")
      ->check(CLI::IsMember({"htamp", "ap2"}));
  cmd->add_option("--propagations", args->propagations, "ap2: budget in propagation steps (default 60000)")
      ->check(CLI::PositiveNumber);
  cmd->callback([args, &ctx] {
    motion::quiet_ompl_logging();
    const scene::Problem problem = scene::load_problem_file(args->problem);
    if (args->planner == "ap2") {
      baselines::Ap2Options o;
      o.seed = args->seed;
      o.timeout = args->timeout;
      o.max_propagations = args->propagations;
      const baselines::Ap2Result r = baselines::solve_ap2(problem, o);
      std::printf("status: %s\n", baselines::status_name(r.status));
      if (!r.message.empty()) std::printf("message: %s\n", r.message.c_str());
      std::printf("ap2: %ld propagations (%.0f per second), %ld grasp tests, %ld tree motions, closest %.3f m\n",
                  r.propagations, r.propagations_per_second, r.grasp_tests, r.tree_motions, r.best_goal_distance);
      std::printf("time: total %.3f s\n", r.planning_time);
      if (r.status != baselines::Ap2Result::Status::Solved) {
        ctx.exit_code = r.status == baselines::Ap2Result::Status::Timeout ? kTimeout : kNegative;
        return;
      }
      std::printf("plan (%zu actions, %.1f s of motion):\n", r.plan.size(), r.hybrid.duration());
      for (size_t i = 0; i < r.plan.size(); ++i) std::printf("  %2zu %s\n", i, r.plan[i].c_str());
      if (!args->out.empty()) sim::write_plan_file(r.hybrid, args->out);
      ctx.exit_code = kOk;
      if (args->execute && !execute_and_judge(problem, r.hybrid, "ap2 plan", baselines::ap2_thresholds(), args->weld))
        ctx.exit_code = kNegative;
      return;
    }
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
    if (args->execute && !execute_and_judge(problem, r.hybrid, "htamp plan", {}, args->weld)) ctx.exit_code = kNegative;
  });
}

}  // namespace htamp::cli
