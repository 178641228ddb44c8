#include "baselines/ap1_refine.h"

#include <algorithm>
#include <memory>

#include "core/stopwatch.h"
#include "reasoning/reasoner.h"
#include "tamp/htamp_planner.h"
#include "tamp/stacking_symbols.h"
#include "tamp/symbolic_task.h"
#include "tamp/task_geometry.h"
#include "task/ff_heuristic.h"
#include "task/ff_planner.h"
#include "task/successor.h"

namespace htamp::baselines {

namespace {

uint64_t restart_seed(uint64_t seed, int restart) {
  uint64_t h = seed * 0xD1B54A32D192ED03ull + static_cast<uint64_t>(restart) * 0x9E3779B97F4A7C15ull + 7;
  h ^= h >> 29;
  return h;
}

}  // namespace

Ap1Result solve_ap1(const scene::Problem& problem, const geometry::RobotModel& robot, const Ap1Options& options) {
  const Stopwatch watch;
  Ap1Result result;
  task::Deadline deadline(options.timeout);

  tamp::SymbolicOptions so;
  so.domain_file = options.domain_file;
  so.region_reach = tamp::goal_region_reach(problem, robot);
  const std::vector<std::array<bool, 2>> reaches = tamp::arm_reach(problem, robot, options.motion);
  const tamp::SymbolicTask symbolic = tamp::build_symbolic_task(problem, reaches, so);
  const tamp::TaskGeometry geometry(symbolic);
  const task::Task& task = symbolic.task;
  const task::State start = task::initial_state(task);
  task::FfHeuristic ff(task);

  double reasoning_seconds = 0, motion_seconds = 0;
  bool out_of_time = false;
  for (int restart = 0; restart < options.restarts && !out_of_time; ++restart) {
    if (deadline.expired()) {
      out_of_time = true;
      break;
    }
    result.restarts = restart;
    const uint64_t seed = restart_seed(options.seed, restart);
    reasoning::Reasoner reasoner(problem, robot, options.motion, seed);
    reasoner.set_arm_reach(reaches);
    tamp::SlotTable slots(geometry, problem, options.slots, restart == 0 ? 0 : seed);
    tamp::HtampContext ctx{problem, geometry, reasoner, slots, {}, {}, nullptr, options.log};
    tamp::MotionSettings ms = options.rrt;
    ms.seed = seed;
    tamp::LazyMotionValidator validator(ctx, robot, start, ms);

    task::State s = start;
    std::vector<task::ActionId> refined;  // the prefix refined so far, from the initial state
    // Plan, refine; on a refusal that teaches something, re-plan from where refinement stopped.
    for (int replan = 0; replan <= options.max_replans && !out_of_time; ++replan) {
      task::PlannerOptions po;
      po.deadline = deadline;
      const task::PlannerResult pr = task::plan_with_ff_strategy(task, ff, s, po);
      ++result.task_plans;
      result.evaluated += pr.result.statistics.evaluated;
      if (pr.result.status == task::SearchStatus::Timeout) {
        out_of_time = true;
        break;
      }
      if (pr.result.status != task::SearchStatus::Solved) {
        result.message = "restart " + std::to_string(restart + 1) + ": no task plan from the refined state";
        break;
      }
      std::optional<task::ActionId> refused;
      bool learned = false;
      for (task::ActionId a : pr.result.plan) {
        if (deadline.expired()) {
          out_of_time = true;
          break;
        }
        const task::State next = task::apply(task, s, a);
        const task::TransitionCheck c = validator.check(s, a, next);
        if (c.accepted) {
          refined.push_back(a);
          s = next;
          continue;
        }
        refused = a;
        for (task::FactId f : c.facts_to_add) {
          if (s.test(f)) continue;
          task::set_fact(task, s, f, true);
          learned = true;
          ++result.learned_facts;
          result.obstructions.push_back(task.fact_name(f));
          if (options.log)
            std::fprintf(options.log, "ap1: after %zu refined actions learns %s\n", refined.size(), task.fact_name(f).c_str());
        }
        break;
      }
      if (out_of_time) break;
      if (refused && learned) {
        ++result.replans;
        continue;
      }
      if (refused) {
        result.message = "restart " + std::to_string(restart + 1) + ": " + task.action_name(*refused) +
                         " cannot be refined and nothing new explains why";
        break;
      }
      std::vector<std::string> names;
      std::optional<plan::HybridPlan> plan = tamp::replay_hybrid_plan(problem, task, validator, start, refined, &names);
      if (!plan) {
        result.message = "restart " + std::to_string(restart + 1) + ": the plan has a transition without motions";
        break;
      }
      result.status = PlannerOutcome::Status::Solved;
      result.message.clear();
      result.plan = std::move(names);
      result.hybrid = std::move(*plan);
      break;
    }
    reasoning_seconds += reasoner.stats().seconds;
    motion_seconds += validator.stats().rrt_seconds;
    result.motion_queries += validator.stats().rrt_queries;
    if (result.status == PlannerOutcome::Status::Solved) break;
  }
  if (out_of_time && result.status != PlannerOutcome::Status::Solved) {
    result.status = PlannerOutcome::Status::Timeout;
    result.message = "time limit reached in restart " + std::to_string(result.restarts + 1);
  }
  result.times.reasoning = reasoning_seconds;
  result.times.motion = motion_seconds;
  result.times.total = watch.seconds();
  result.times.task = std::max(0.0, result.times.total - reasoning_seconds - motion_seconds);
  return result;
}

}  // namespace htamp::baselines
