#include "tamp/htamp_planner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "core/error.h"
#include "tamp/geometric_checker.h"
#include "tamp/stacking_symbols.h"
#include "task/checked_heuristic.h"
#include "task/ff_heuristic.h"
#include "task/enforced_hill_climbing.h"
#include "task/ff_planner.h"
#include "task/successor.h"

namespace htamp::tamp {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

uint64_t trial_seed(uint64_t seed, int trial) {
  uint64_t h = seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(trial) * 0xBF58476D1CE4E5B9ull + 1;
  h ^= h >> 31;
  return h;
}

}  // namespace

const char* status_name(HtampResult::Status s) {
  switch (s) {
    case HtampResult::Status::Solved:
      return "solved";
    case HtampResult::Status::NoPlan:
      return "no-plan";
    case HtampResult::Status::Timeout:
      return "timeout";
  }
  return "?";
}

std::vector<std::array<bool, 2>> arm_reach(const scene::Problem& problem, const geometry::RobotModel& robot,
                                           const reasoning::MotionParams& params) {
  const geometry::IkSolver ik[2] = {geometry::IkSolver(robot, geometry::Arm::Left),
                                    geometry::IkSolver(robot, geometry::Arm::Right)};
  std::vector<std::array<bool, 2>> out;
  for (const scene::MovableObject& m : problem.movable) {
    const std::vector<scene::Grasp> grasps = scene::object_grasps(problem, m);
    std::array<bool, 2> r{false, false};
    for (int a = 0; a < 2; ++a)
      r[a] = arm_reaches_pose(ik[a], a == 0 ? geometry::Arm::Left : geometry::Arm::Right, m.pose, grasps);
    (void)params;
    out.push_back(r);
  }
  return out;
}

HtampResult solve_htamp(const scene::Problem& problem, const geometry::RobotModel& robot, const HtampOptions& options) {
  const auto t0 = Clock::now();
  HtampResult result;
  task::Deadline deadline(options.timeout);

  SymbolicOptions so;
  so.domain_file = options.domain_file;
  so.away_slots = options.away_slots;
  const auto tg = Clock::now();
  so.region_reach = goal_region_reach(problem, robot);
  const std::vector<std::array<bool, 2>> reaches = arm_reach(problem, robot, options.motion);
  const SymbolicTask symbolic = build_symbolic_task(problem, reaches, so);
  result.times.grounding = since(tg);
  const TaskGeometry geometry(symbolic);
  const task::Task& task = symbolic.task;
  result.facts = task.num_facts();
  result.actions = task.num_actions();

  // A reasoner's answers and pick skeletons depend on the geometry and its seed (the IK postures it
  // found) alone, not on the trial: trials reuse what earlier ones computed, with the lemmas learned from
  // it. A trial whose search failed drew postures that (for all it knows) allow no plan: the next one
  // starts from a reasoner with another seed (Alg. 3's restart resamples the geometry) and its own lemmas.
  std::unique_ptr<reasoning::Reasoner> owned;
  std::unique_ptr<LemmaStore> owned_lemmas;
  int failed_searches = 0;  // each gives the next reasoner its seed
  long lemma_count = 0, cache_hits = 0, cache_misses = 0;
  reasoning::ReasonerStats spent;
  auto retire_reasoner = [&] {
    lemma_count += owned_lemmas->size();
    cache_hits += owned->cache().hits;
    cache_misses += owned->cache().misses;
    spent.seconds += owned->stats().seconds;
    spent.reachability_seconds += owned->stats().reachability_seconds;
    spent.spatial_seconds += owned->stats().spatial_seconds;
    spent.manipulation_seconds += owned->stats().manipulation_seconds;
    owned.reset();
    owned_lemmas.reset();
  };
  for (int trial = 0; trial < options.max_trials; ++trial) {
    if (!owned) {  // the first trial, or the last one's search failed
      reasoning::MotionParams params = options.motion;
      if (2 * failed_searches >= options.max_trials)
        params.clearance = std::min(params.clearance, options.fallback_clearance);
      owned = std::make_unique<reasoning::Reasoner>(problem, robot, params,
                                                    trial_seed(options.seed, 1000 * failed_searches));
      owned->set_arm_reach(reaches);
      owned_lemmas = std::make_unique<LemmaStore>();
    }
    reasoning::Reasoner& reasoner = *owned;
    LemmaStore& lemmas = *owned_lemmas;
    if (deadline.expired()) {
      result.status = HtampResult::Status::Timeout;
      break;
    }
    result.trials = trial + 1;
    const uint64_t seed = trial_seed(options.seed, trial);
    SlotTable slots(geometry, problem, options.slots, trial == 0 ? 0 : seed);
    HtampContext ctx{problem, geometry, reasoner, slots, {}, {}, &lemmas, options.log};
    GeometricChecker checker(ctx);
    task::FfHeuristic ff(task);
    const int max_updates =
        std::max(options.max_updates, options.max_updates_per_object * static_cast<int>(problem.movable.size()));
    task::CheckedRelaxedPlanHeuristic heuristic(task, ff, checker, max_updates);
    const task::State start = task::initial_state(task);
    MotionSettings ms = options.rrt;
    ms.seed = seed;
    LazyMotionValidator validator(ctx, robot, start, ms);

    // Alg. 3: enforced hill-climbing; when it gets stuck, a new trial with freshly sampled geometry. The
    // last trial falls back to FF's complete best-first search.
    task::PlannerResult pr;
    if (trial + 1 < options.max_trials) {
      task::EhcOptions eo;
      eo.deadline = deadline;
      eo.validator = &validator;
      eo.max_plateau_evaluations = options.max_plateau_evaluations;
      pr.result = task::enforced_hill_climbing(task, heuristic, start, eo);
    } else {
      task::PlannerOptions po;
      po.deadline = deadline;
      po.validator = &validator;
      pr = task::plan_with_ff_strategy(task, heuristic, start, po);
    }
    result.evaluated += pr.result.statistics.evaluated;
    result.expanded += pr.result.statistics.expanded;
    result.rejected_transitions += pr.result.statistics.rejected_transitions;
    result.heuristic_rejections += checker.stats().rejections;
    if (options.log)
      std::fprintf(options.log, "trial %d: search %s after %ld evaluations; reasoner picks %ld (skeletons %ld), places %ld, placements %ld; %.3f s = %.3f + %.3f + %.3f\n",
                   trial + 1, task::to_string(pr.result.status), pr.result.statistics.evaluated, reasoner.stats().pick_queries, reasoner.stats().pick_skeletons,
                   reasoner.stats().place_queries, reasoner.stats().placements, reasoner.stats().seconds,
                   reasoner.stats().reachability_seconds, reasoner.stats().spatial_seconds,
                   reasoner.stats().manipulation_seconds);
    result.times.motion += validator.stats().rrt_seconds;
    result.motion_queries += validator.stats().rrt_queries;
    result.learned_facts += checker.stats().facts;

    if (pr.result.status == task::SearchStatus::Timeout) {
      result.status = HtampResult::Status::Timeout;
      result.message = "time limit reached in trial " + std::to_string(trial + 1);
      break;
    }
    if (pr.result.status != task::SearchStatus::Solved) {
      result.message = std::string("trial ") + std::to_string(trial + 1) + ": search " + task::to_string(pr.result.status);
      retire_reasoner();
      ++failed_searches;
      continue;
    }

    // Replay the plan through the validator's records: the hybrid plan.
    std::vector<std::string> names;
    std::optional<sim::HybridPlan> plan = replay_hybrid_plan(problem, task, validator, start, pr.result.plan, &names);
    if (!plan) {
      result.message = "trial " + std::to_string(trial + 1) + ": the plan has a transition without motions";
      continue;
    }
    result.status = HtampResult::Status::Solved;
    result.plan = std::move(names);
    result.hybrid = std::move(*plan);
    result.message.clear();
    break;
  }
  if (owned) retire_reasoner();
  result.lemmas = lemma_count;
  result.cache_hits = cache_hits;
  result.cache_misses = cache_misses;
  result.times.reasoning = spent.seconds;
  result.times.reachability = spent.reachability_seconds;
  result.times.spatial = spent.spatial_seconds;
  result.times.manipulation = spent.manipulation_seconds;
  result.times.total = since(t0);
  result.times.task = std::max(0.0, result.times.total - result.times.grounding - result.times.reasoning - result.times.motion);
  return result;
}

}  // namespace htamp::tamp
