// `htamp solve PROBLEM.yaml [--planner htamp|ap1|ap2]`: one planner end to end (src/tamp, src/baselines).
// Prints the symbolic plan, the time split (task / reasoning / motion) and the counters every planner
// reports; --out writes the hybrid plan (htamp-plan v1), --execute runs it in MuJoCo and prints the physics
// verdict (Ap2's verdict allows pushed objects, not fallen or tipped ones). Exit codes (command.h): 0 solved
// (and, with --execute, the goal holds in physics), 1 no plan, not applicable, or the goal failed in
// physics, 2 bad input, 3 time-out.
// `htamp bench pick-query`: the cost of the reasoning's pick queries on a cluttered table.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <iostream>
#include <optional>
#include <memory>

#include "baselines/planner.h"
#include "cli/command.h"
#include "cli/heartbeat.h"
#include "core/error.h"
#include "core/stopwatch.h"
#include "geometry/model_paths.h"
#include "motion/ompl_logging.h"
#include "reasoning/reasoner.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "plan/plan_json.h"
#include "sim/execution_monitor.h"
#include "sim/plan_runner.h"

namespace htamp::cli {
namespace {

// Runs the plan in MuJoCo, prints the verdict; true when it succeeds.
bool execute_and_judge(const scene::Problem& problem, const plan::HybridPlan& plan, const std::string& label,
                       const sim::VerdictThresholds& thresholds, bool weld, bool monitor, bool trace) {
  sim::RunOptions ro;
  ro.execution.weld_grasps = weld;
  ro.thresholds = thresholds;
  ro.trace = trace ? stderr : nullptr;
  std::optional<sim::MonitorWithModel> watch;  // the robot model is read only when monitoring
  if (monitor) {
    sim::MonitorOptions mo;
    mo.log = ro.trace;
    ro.execution.monitor = &watch.emplace(problem, plan, mo).monitor;
  }
  sim::PlanRunner runner(problem, ro);
  const sim::Verdict v = runner.run(plan, label);
  std::cout << sim::verdict_to_json(v) << "\n";
  if (watch) std::printf("%s\n", watch->monitor.summary().c_str());
  std::printf("physics verdict: %s\n", v.success() ? "success" : "failure");
  return v.success();
}

}  // namespace

namespace {

// Every (arm, object, candidate grasp) pick query of a generated cluttered table, three times: cold (IK
// skeletons and contacts), again in the same world (answers cached), and in worlds where one other object
// is lifted away (a new world: skeletons reused; answers reused unless that object is near the grasp).
struct BenchPickArgs {
  int objects = 25;
  uint64_t seed = 1;
  std::string out;
};

void run_bench_pick_query(const BenchPickArgs& a, CommandContext& ctx) {
  scene::ClutterParams params;
  params.objects = a.objects;
  params.seed = a.seed;
  const scene::Problem problem = scene::generate_clutter(params).problem;
  const auto robot = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
  reasoning::Reasoner reasoner(problem, robot, reasoning::MotionParams{}, a.seed);
  const reasoning::WorldView w0 = reasoning::initial_world(problem);
  const int n = static_cast<int>(problem.movable.size());
  struct Pass {
    long queries = 0, computed = 0, skeletons = 0, free = 0;
    double seconds = 0;
  };
  auto run = [&](const reasoning::WorldView& w, int skip, Pass& pass) {
    const reasoning::ReasonerStats before = reasoner.stats();
    const Stopwatch watch;
    for (int o = 0; o < n; ++o) {
      if (o == skip) continue;
      for (geometry::Arm arm : {geometry::Arm::Left, geometry::Arm::Right})
        for (int g : reasoning::candidate_grasps(arm, w.poses[o], reasoner.grasps(o), reasoner.params().max_grasps)) {
          ++pass.queries;
          pass.free += reasoner.pick(w, arm, o, w.poses[o], g).free() ? 1 : 0;
        }
    }
    pass.seconds += watch.seconds();
    pass.computed += reasoner.stats().pick_queries - before.pick_queries;
    pass.skeletons += reasoner.stats().pick_skeletons - before.pick_skeletons;
  };
  Pass cold, same, moved;
  run(w0, -1, cold);
  run(w0, -1, same);
  for (int k = 0; k < n; k += std::max(1, n / 5)) {  // five worlds, each with one object taken away
    reasoning::WorldView w = w0;
    w.present[k] = false;
    run(w, k, moved);
  }
  std::ostringstream out;
  out << "htamp bench pick-query --objects " << a.objects << " --seed " << a.seed << "\n"
      << "scene: " << n << " movable objects; Release build, one thread, wall clock (shared machine)\n";
  auto line = [&](const char* name, const Pass& p) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%-26s %6ld queries, %6ld computed (%5ld IK skeletons), %5ld free; %8.3f ms per query\n",
                  name, p.queries, p.computed, p.skeletons, p.free, 1e3 * p.seconds / std::max(1L, p.queries));
    out << buf;
  };
  line("cold (initial world)", cold);
  line("same world again", same);
  line("one object taken away x5", moved);
  std::cout << out.str();
  if (!a.out.empty()) {
    std::ofstream f(a.out);
    if (!f) throw InputError(SourceLocation{a.out}, "cannot write the benchmark report");
    f << out.str();
  }
  ctx.exit_code = kOk;
}

}  // namespace

void register_tamp_commands(CLI::App& app, CommandContext& ctx) {
  {
    auto b = std::make_shared<BenchPickArgs>();
    CLI::App* c = bench_command(app)->add_subcommand("pick-query", "cost of the reasoning's pick queries on a cluttered table");
    c->add_option("--objects,-n", b->objects, "N objects around the target (default 25)")->check(CLI::Range(1, 60));
    c->add_option("--seed,-s", b->seed, "scene and reasoner seed (default 1)")->transform(unsigned_decimal());
    c->add_option("--out,-o", b->out, "also write the report here");
    c->callback([b, &ctx] { run_bench_pick_query(*b, ctx); });
  }
  struct Args {
    std::string problem, out;
    std::string planner = "htamp";
    baselines::PlannerSettings settings;
    bool execute = false;
    bool weld = false;
    bool monitor = false;
    bool trace = false;  // the execution's step trace on stderr
    bool log = false;    // the planner's narration (learned facts, validations, samples) on stderr
    double heartbeat = 30;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("solve", "plan a problem (HTAMP or a baseline), optionally run it in MuJoCo");
  cmd->add_option("problem", args->problem, "problem file (YAML)")->required();
  cmd->add_option("--planner", args->planner, "htamp (default), ap1 (plan, refine, re-plan from the failure) or ap2 (KPIECE over MuJoCo states, grasp problems)")
      ->check(CLI::IsMember(baselines::planner_names()));
  cmd->add_option("--seed,-s", args->settings.seed, "seed of every random choice (default 1)")
      ->transform(unsigned_decimal());
  cmd->add_option("--timeout,-t", args->settings.timeout, "seconds for planning (default 60; 0: none)")
      ->check(seconds());
  cmd->add_option("--trials", args->settings.trials, "htamp: restarts with resampled geometry (default 200)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--propagations", args->settings.propagations, "ap2: budget in propagation steps (default 6000)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out,-o", args->out, "write the hybrid plan (JSON) here");
  cmd->add_flag("--execute", args->execute, "run the plan in MuJoCo and print the physics verdict");
  cmd->add_flag("--weld", args->weld, "with --execute: attach grasped objects by welds (diagnosis)");
  cmd->add_flag("--monitor", args->monitor,
                "with --execute: re-plan each pick and place from the object's pose read from the simulation");
  cmd->add_flag("--trace", args->trace, "with --execute: print each step's object poses and contacts on stderr");
  cmd->add_flag("--log", args->log, "print what the planner learns, validates and samples on stderr");
  cmd->add_option("--clearance", args->settings.clearance, "m the hand keeps from movable objects on straight motions (default 0.004)")
      ->check(CLI::Range(0.0, 0.02));
  add_heartbeat_option(cmd, args->heartbeat);
  cmd->callback([args, &ctx] {
    motion::quiet_ompl_logging();
    const scene::Problem problem = scene::load_problem_file(args->problem);
    baselines::PlannerSettings settings = args->settings;
    settings.log = args->log ? stderr : nullptr;
    const auto planner = baselines::make_planner(args->planner, settings);
    Heartbeat heartbeat(stderr, "htamp solve", args->heartbeat);
    heartbeat.stage("planning");
    const baselines::PlannerOutcome r = planner->solve(problem);
    heartbeat.stage("writing the plan");
    std::printf("planner: %s\n", planner->name());
    std::printf("status: %s\n", baselines::status_name(r.status));
    if (!r.message.empty()) std::printf("message: %s\n", r.message.c_str());
    std::printf("%s\n", r.details.c_str());
    std::printf("time: total %.3f s = task %.3f + geometric reasoning %.3f + motion planning %.3f\n", r.times.total, r.times.task,
                r.times.reasoning, r.times.motion);
    // -1: the planner has no such counter (Ap2 has no motion planner, heuristic or learned facts).
    auto count = [](long n) { return n < 0 ? std::string("n/a") : std::to_string(n); };
    std::printf("counters: motion-planner calls %s, objects moved %d, re-plans %d, heuristic evaluations %s, "
                "learned facts %s\n",
                count(r.counters.motion_planner_calls).c_str(), r.counters.objects_moved, r.counters.replans,
                count(r.counters.heuristic_evaluations).c_str(), count(r.counters.learned_facts).c_str());
    if (r.status != baselines::PlannerOutcome::Status::Solved) {
      ctx.exit_code = r.status == baselines::PlannerOutcome::Status::Timeout ? kTimeout : kNegative;
      return;
    }
    std::printf("plan (%zu actions, %.1f s of motion):\n", r.plan.size(), r.hybrid.duration());
    for (size_t i = 0; i < r.plan.size(); ++i) std::printf("  %2zu %s\n", i, r.plan[i].c_str());
    if (!args->out.empty()) plan::write_plan_file(r.hybrid, args->out);
    ctx.exit_code = kOk;
    if (args->execute) heartbeat.stage("executing");
    if (args->execute &&
        !execute_and_judge(problem, r.hybrid, std::string(planner->name()) + " plan", r.thresholds, args->weld,
                            args->monitor, args->trace))
      ctx.exit_code = kNegative;
  });
}

}  // namespace htamp::cli
