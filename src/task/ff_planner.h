// FF's search strategy: enforced hill-climbing with helpful-action pruning, goal entry by goal entry
// along the goal agenda (goal_agenda.h), and when it fails, greedy best-first search from the start on
// the same heuristic towards the whole goal (complete). Or best-first alone.
//
// Before best-first search, projections of the task (pattern_dead_ends.h) are computed: they may
// prove the task unsolvable outright, and otherwise keep best-first search out of the dead ends they
// recognize.
#pragma once

#include "task/best_first_search.h"
#include "task/enforced_hill_climbing.h"
#include "task/pattern_dead_ends.h"

namespace htamp::task {

// EnforcedHillClimbing: FF's recipe (EHC, then best-first when it fails). EnforcedHillClimbingOnly: the
// same without the fall-back — Failed instead — for callers whose transitions are expensive to validate
// (HTAMP motion-plans each), which prefer a restart with new geometry to a complete search.
enum class SearchMode { EnforcedHillClimbing, EnforcedHillClimbingOnly, BestFirst };

struct PlannerOptions {
  SearchMode mode = SearchMode::EnforcedHillClimbing;
  Deadline deadline;
  TransitionValidator* validator = nullptr;
  bool goal_agenda = true;  // used only with a heuristic that supports other goals
  // Enforced hill-climbing hands over to best-first search when one plateau search evaluates more
  // states than this (0: never, as in FF).
  long max_plateau_evaluations = 10000;
  // When enforced hill-climbing along the goal agenda fails, try once more with detours: before each
  // entry, reach the landmarks reasonably ordered before its goals (reasonable_orderings.h).
  bool reasonable_orderings = true;
  // The best-first search's open lists (fall-back or mode): h_FF's, the landmark count's as LAMA does,
  // and novelty within h_FF's plateaus. The landmark lists are left out where the projections found
  // dead ends.
  std::vector<OpenListSpec> best_first_lists = lama_open_lists(/*novelty=*/true);
  // Projection dead-end detection, never on tasks with dynamic facts (the projections do not model
  // them). In two rounds: small projections (`first_patterns`) before best-first search (once the
  // climbs have failed); when best-first search then registers `first_round_states` states without a
  // plan, the larger `patterns`, and best-first search again from the start.
  bool pattern_dead_ends = true;
  PatternDeadEndOptions first_patterns{2, 20000, 30'000'000, 8};
  long first_round_states = 100'000;
  PatternDeadEndOptions patterns;
};

struct PlannerResult {
  SearchResult result;   // statistics summed over both searches
  bool used_reasonable_orderings = false;  // the second climb, with detours, ran
  bool used_fallback = false;
  PatternDeadEndStatistics patterns;  // of the last round computed (patterns_tried > 0)
  int pattern_rounds = 0;
};

PlannerResult plan_with_ff_strategy(const Task& task, Heuristic& heuristic, const State& start, const PlannerOptions& options);

// Enforced hill-climbing entry by entry along `agenda` (each entry's goals kept for the entries after it,
// the last aiming at the task's goal), with the options' deadline, validator and plateau limit; no
// fall-back: Failed where a climb gets stuck.
SearchResult climb_goal_agenda(const Task& task, Heuristic& heuristic, const State& start,
                               const std::vector<std::vector<FactId>>& agenda, const PlannerOptions& options);

}  // namespace htamp::task
