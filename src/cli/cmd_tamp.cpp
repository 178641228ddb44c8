// `htamp solve PROBLEM.yaml [--planner htamp|ap2]`: one planner end to end (src/tamp, src/baselines).
// Prints the symbolic plan, the time split (task / reasoning / motion) and the counters every planner
// reports; --out writes the hybrid plan (htamp-plan v1), --execute runs it in MuJoCo and prints the physics
// verdict (Ap2's verdict allows pushed objects, not fallen or tipped ones). Exit codes (command.h): 0 solved
// (and, with --execute, the goal holds in physics), 1 no plan, not applicable, or the goal failed in
// physics, 2 bad input, 3 time-out.
#include <cstdio>
#include <iostream>
#include <memory>

#include "baselines/planner.h"
#include "cli/command.h"
#include "core/error.h"
#include "motion/ompl_logging.h"
#include "scene/problem_yaml.h"
#include "sim/plan_json.h"
#include "sim/plan_runner.h"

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
    std::string planner = "htamp";
    baselines::PlannerSettings settings;
    bool execute = false;
    bool weld = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("solve", "plan a problem (HTAMP or a baseline), optionally run it in MuJoCo");
  cmd->add_option("problem", args->problem, "problem file (YAML)")->required();
  cmd->add_option("--planner", args->planner, "htamp (default) or ap2 (KPIECE over MuJoCo states, grasp problems)")
      ->check(CLI::IsMember(baselines::planner_names()));
  cmd->add_option("--seed,-s", args->settings.seed, "seed of every random choice (default 1)");
  cmd->add_option("--timeout,-t", args->settings.timeout, "seconds for planning (default 60; 0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--trials", args->settings.trials, "htamp: restarts with resampled geometry (default 5)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--propagations", args->settings.propagations, "ap2: budget in propagation steps (default 6000)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out,-o", args->out, "write the hybrid plan (JSON) here");
  cmd->add_flag("--execute", args->execute, "run the plan in MuJoCo and print the physics verdict");
  cmd->add_flag("--weld", args->weld, "with --execute: attach grasped objects by welds (diagnosis)");
  cmd->callback([args, &ctx] {
    motion::quiet_ompl_logging();
    const scene::Problem problem = scene::load_problem_file(args->problem);
    const auto planner = baselines::make_planner(args->planner, args->settings);
    const baselines::PlannerOutcome r = planner->solve(problem);
    std::printf("planner: %s\n", planner->name());
    std::printf("status: %s\n", baselines::status_name(r.status));
    if (!r.message.empty()) std::printf("message: %s\n", r.message.c_str());
    std::printf("%s\n", r.details.c_str());
    std::printf("time: total %.3f s = task %.3f + geometric reasoning %.3f + motion planning %.3f\n", r.times.total, r.times.task,
                r.times.reasoning, r.times.motion);
    std::printf("counters: motion-planner calls %ld, objects moved %d, re-plans %d\n",
                r.counters.motion_planner_calls, r.counters.objects_moved, r.counters.replans);
    if (r.status != baselines::PlannerOutcome::Status::Solved) {
      ctx.exit_code = r.status == baselines::PlannerOutcome::Status::Timeout ? kTimeout : kNegative;
      return;
    }
    std::printf("plan (%zu actions, %.1f s of motion):\n", r.plan.size(), r.hybrid.duration());
    for (size_t i = 0; i < r.plan.size(); ++i) std::printf("  %2zu %s\n", i, r.plan[i].c_str());
    if (!args->out.empty()) sim::write_plan_file(r.hybrid, args->out);
    ctx.exit_code = kOk;
    if (args->execute &&
        !execute_and_judge(problem, r.hybrid, std::string(planner->name()) + " plan", r.thresholds, args->weld))
      ctx.exit_code = kNegative;
  });
}

}  // namespace htamp::cli
