#include "tamp/htamp_planner.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "core/error.h"
#include "core/stopwatch.h"
#include "tamp/geometric_checker.h"
#include "tamp/split_carries.h"
#include "tamp/stacking_symbols.h"
#include "task/checked_heuristic.h"
#include "task/ff_heuristic.h"
#include "task/ff_planner.h"
#include "task/goal_agenda.h"
#include "task/plan_loops.h"
#include "task/successor.h"

namespace htamp::tamp {

namespace {

uint64_t trial_seed(uint64_t seed, int trial) {
  uint64_t h = seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(trial) * 0xBF58476D1CE4E5B9ull + 1;
  h ^= h >> 31;
  return h;
}

// The reasoner the trials share, and the totals of those retired. A reasoner's answers and pick
// skeletons depend on the geometry and its seed (the IK postures it found) alone, not on the trial:
// trials reuse what earlier ones computed, with the lemmas learned from it. A trial whose search failed
// drew postures that (for all it knows) allow no plan: the next one starts from a reasoner with another
// seed (Alg. 3's restart resamples the geometry) and its own lemmas.
class TrialReasoners {
 public:
  // All must outlive this object.
  TrialReasoners(const scene::Problem& problem, const geometry::RobotModel& robot, const HtampOptions& options,
                 const std::vector<std::array<bool, 2>>& reaches)
      : problem_(problem), robot_(robot), options_(options), reaches_(reaches) {}

  // Makes a reasoner unless there is one (there is none before the first trial and after a failed search).
  void prepare() {
    if (current_) return;
    reasoning::MotionParams params = options_.motion;
    if (failed_searches_ >= options_.fallback_after)
      params.clearance = std::min(params.clearance, options_.fallback_clearance);
    current_ = std::make_unique<reasoning::Reasoner>(problem_, robot_, params,
                                                     trial_seed(options_.seed, 1000 * failed_searches_));
    current_->set_arm_reach(reaches_);
    lemmas_ = std::make_unique<LemmaStore>();
  }
  reasoning::Reasoner& reasoner() { return *current_; }
  LemmaStore& lemmas() { return *lemmas_; }

  // The current reasoner's trial failed its search: the next trial gets a new one. A search refused at
  // its start state before the reasoner was asked for any place failed on the picks at the objects' own
  // poses, which a new seed changes only through IK restarts: after two of them the trials fall back to
  // the smaller clearance at once instead of after fallback_after of them (clutter-40 spent 10 identical
  // trials there).
  void search_failed(bool refused_at_start) {
    const bool without_places = current_->stats().place_queries == 0;
    retire();
    ++failed_searches_;
    if (refused_at_start && without_places && ++start_failures_ >= 2)
      failed_searches_ = std::max(failed_searches_, options_.fallback_after);
  }

  // Retires the current reasoner and writes the totals of all into `result`.
  void report(HtampResult& result) {
    if (current_) retire();
    result.lemmas = lemma_count_;
    result.cache_hits = cache_hits_;
    result.cache_misses = cache_misses_;
    result.times.reasoning = spent_.seconds;
    result.times.reachability = spent_.reachability_seconds;
    result.times.spatial = spent_.spatial_seconds;
    result.times.manipulation = spent_.manipulation_seconds;
  }

 private:
  void retire() {
    lemma_count_ += lemmas_->size();
    cache_hits_ += current_->cache().hits;
    cache_misses_ += current_->cache().misses;
    spent_ += current_->stats();
    current_.reset();
    lemmas_.reset();
  }

  const scene::Problem& problem_;
  const geometry::RobotModel& robot_;
  const HtampOptions& options_;
  const std::vector<std::array<bool, 2>>& reaches_;
  std::unique_ptr<reasoning::Reasoner> current_;
  std::unique_ptr<LemmaStore> lemmas_;
  int failed_searches_ = 0;  // each gives the next reasoner its seed
  int start_failures_ = 0;   // of them, refused at the start state before any place query
  long lemma_count_ = 0, cache_hits_ = 0, cache_misses_ = 0;
  reasoning::ReasonerStats spent_;
};

// What the trials of one problem share, besides the reasoner.
struct TrialSetting {
  const scene::Problem& problem;
  const geometry::RobotModel& robot;
  const HtampOptions& options;
  const TaskGeometry& geometry;
  const task::Task& task;
  const task::Deadline& deadline;
  // The goal entries the climbs take in turn (task::compute_goal_layers): a goal waiting for another's
  // (B on A, A in the tray) comes after it, so nothing is carried towards it early and parked.
  const std::vector<std::vector<task::FactId>>& agenda;
};

enum class TrialEnd { Solved, Timeout, SearchFailed, NoMotions };

// Alg. 3's search: enforced hill-climbing along the goal layers; when it gets stuck, a new trial with
// freshly sampled geometry. The last trial falls back to FF's complete best-first search.
task::SearchResult trial_search(const TrialSetting& t, task::Heuristic& heuristic, const task::State& start,
                                LazyMotionValidator& validator, bool last) {
  task::PlannerOptions po;
  po.deadline = t.deadline;
  po.validator = &validator;
  if (!last) {
    po.max_plateau_evaluations = t.options.max_plateau_evaluations;
    return task::climb_goal_agenda(t.task, heuristic, start, t.agenda, po);
  }
  return task::plan_with_ff_strategy(t.task, heuristic, start, po).result;
}

// Adds a trial's search, heuristic and motion statistics to the totals over all trials.
void add_trial_statistics(const task::SearchStatistics& search, const CheckerStats& checker,
                          const ValidatorStats& motion, HtampResult& result) {
  result.evaluated += search.evaluated;
  result.expanded += search.expanded;
  result.rejected_transitions += search.rejected_transitions;
  result.heuristic_rejections += checker.rejections;
  result.times.motion += motion.rrt_seconds;
  result.motion_queries += motion.rrt_queries;
  result.learned_facts += checker.facts;
}

void log_trial(std::FILE* log, int trial, const task::SearchResult& search, reasoning::Reasoner& reasoner) {
  if (!log) return;
  const reasoning::ReasonerStats& r = reasoner.stats();
  std::fprintf(log, "trial %d: search %s after %ld evaluations; reasoner picks %ld (skeletons %ld), places %ld, placements %ld; %.3f s = %.3f + %.3f + %.3f; clearance %.1f mm\n",
               trial + 1, task::to_string(search.status), search.statistics.evaluated, r.pick_queries, r.pick_skeletons,
               r.place_queries, r.placements, r.seconds, r.reachability_seconds, r.spatial_seconds,
               r.manipulation_seconds, 1000 * reasoner.params().clearance);
}

// The plan with its split carries merged (split_carries.h), realized again from the start by a validator
// of its own (the search's records stay as they were); nullopt when nothing merges or a transition of
// the shorter plan finds no motion.
std::optional<plan::HybridPlan> shorter_plan(const TrialSetting& t, const HtampContext& ctx, const task::State& start,
                                             const MotionSettings& ms, const std::vector<task::ActionId>& kept,
                                             std::vector<std::string>& names, HtampResult& result) {
  const std::vector<task::ActionId> merged = merge_split_carries(t.geometry, start, kept);
  if (merged.size() == kept.size()) return std::nullopt;
  HtampContext fresh{ctx.problem, ctx.geometry, ctx.reasoner, ctx.slots, {}, ctx.transfer_grasp, ctx.lemmas, ctx.log};
  LazyMotionValidator validator(fresh, t.robot, start, ms);
  task::State s = start;
  bool realized = true;
  for (task::ActionId a : merged) {
    const task::State to = task::apply(t.task, s, a);
    if (!validator.check(s, a, to).accepted) {
      realized = false;
      break;
    }
    s = to;
  }
  result.times.motion += validator.stats().rrt_seconds;
  result.motion_queries += validator.stats().rrt_queries;
  if (!realized) return std::nullopt;
  std::vector<std::string> merged_names;
  std::optional<plan::HybridPlan> plan = replay_hybrid_plan(t.problem, t.task, validator, start, merged, &merged_names);
  if (plan) names = std::move(merged_names);
  return plan;
}

// One trial (0-based): slots sampled with its seed, the search guided by the geometric heuristic with
// motions planned lazily, its statistics added to `result`, and when solved the hybrid plan in `result`.
TrialEnd run_trial(const TrialSetting& t, int trial, reasoning::Reasoner& reasoner, LemmaStore& lemmas,
                   HtampResult& result) {
  const HtampOptions& options = t.options;
  const uint64_t seed = trial_seed(options.seed, trial);
  SlotTable slots(t.geometry, t.problem, options.slots, trial == 0 ? 0 : seed);
  HtampContext ctx{t.problem, t.geometry, reasoner, slots, {}, {}, &lemmas, options.log};
  GeometricChecker checker(ctx);
  task::FfHeuristic ff(t.task);
  const int max_updates =
      std::max(options.max_updates, options.max_updates_per_object * static_cast<int>(t.problem.movable.size()));
  task::CheckedRelaxedPlanHeuristic heuristic(t.task, ff, checker, max_updates);
  const task::State start = task::initial_state(t.task);
  MotionSettings ms = options.rrt;
  ms.seed = seed;
  LazyMotionValidator validator(ctx, t.robot, start, ms);

  const task::SearchResult search = trial_search(t, heuristic, start, validator, trial + 1 >= options.max_trials);
  add_trial_statistics(search.statistics, checker.stats(), validator.stats(), result);
  log_trial(options.log, trial, search, reasoner);
  if (search.status == task::SearchStatus::Timeout) {
    result.status = HtampResult::Status::Timeout;
    result.message = "time limit reached in trial " + std::to_string(trial + 1);
    return TrialEnd::Timeout;
  }
  if (search.status != task::SearchStatus::Solved) {
    result.message = std::string("trial ") + std::to_string(trial + 1) + ": search " + task::to_string(search.status);
    return TrialEnd::SearchFailed;
  }

  // Replay the plan through the validator's records: the hybrid plan. Without its loops: a Move an arm
  // takes and retreats from at once can only graze (clutter-35 scene 1: such a retreat pushed obj04 12 mm,
  // and the later pick hit it); the states left are the plan's, whose motions the validator recorded.
  const std::vector<task::ActionId> kept = task::without_loops(t.task, start, search.plan);
  std::vector<std::string> names;
  std::optional<plan::HybridPlan> plan = shorter_plan(t, ctx, start, ms, kept, names, result);
  if (!plan) plan = replay_hybrid_plan(t.problem, t.task, validator, start, kept, &names);
  if (!plan) {
    result.message = "trial " + std::to_string(trial + 1) + ": the plan has a transition without motions";
    return TrialEnd::NoMotions;
  }
  result.status = HtampResult::Status::Solved;
  result.plan = std::move(names);
  result.hybrid = std::move(*plan);
  result.message.clear();
  return TrialEnd::Solved;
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
      r[a] = arm_reaches_pose(ik[a], geometry::arm_of(a), m.pose, grasps);
    (void)params;
    out.push_back(r);
  }
  return out;
}

HtampResult solve_htamp(const scene::Problem& problem, const geometry::RobotModel& robot, const HtampOptions& options) {
  const Stopwatch total;
  HtampResult result;
  task::Deadline deadline(options.timeout);

  SymbolicOptions so;
  so.domain_file = options.domain_file;
  so.away_slots = options.away_slots;
  const Stopwatch grounding;
  so.region_reach = goal_region_reach(problem, robot);
  const std::vector<std::array<bool, 2>> reaches = arm_reach(problem, robot, options.motion);
  const SymbolicTask symbolic = build_symbolic_task(problem, reaches, so);
  result.times.grounding = grounding.seconds();
  const TaskGeometry geometry(symbolic);
  const task::Task& task = symbolic.task;
  result.facts = task.num_facts();
  result.actions = task.num_actions();

  // Alg. 3's restarts: a trial that failed its search gets a new reasoner, one that found no motions
  // for its plan keeps it.
  const std::vector<std::vector<task::FactId>> agenda = task::compute_goal_layers(task);
  const TrialSetting setting{problem, robot, options, geometry, task, deadline, agenda};
  TrialReasoners reasoners(problem, robot, options, reaches);
  for (int trial = 0; trial < options.max_trials; ++trial) {
    reasoners.prepare();
    if (deadline.expired()) {
      result.status = HtampResult::Status::Timeout;
      break;
    }
    result.trials = trial + 1;
    const long evaluated = result.evaluated;
    const TrialEnd end = run_trial(setting, trial, reasoners.reasoner(), reasoners.lemmas(), result);
    if (end == TrialEnd::SearchFailed)
      reasoners.search_failed(result.evaluated - evaluated <= 1);
    if (end == TrialEnd::Solved || end == TrialEnd::Timeout) break;
  }
  reasoners.report(result);
  result.times.total = total.seconds();
  result.times.task = std::max(0.0, result.times.total - result.times.grounding - result.times.reasoning - result.times.motion);
  return result;
}

}  // namespace htamp::tamp
