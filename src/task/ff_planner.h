// FF's search strategy: enforced hill-climbing with helpful-action pruning, goal entry by goal entry
// along the goal agenda (goal_agenda.h), and when it fails, greedy best-first search from the start on
// the same heuristic towards the whole goal (complete). Or best-first alone.
#pragma once

#include "task/best_first_search.h"
#include "task/enforced_hill_climbing.h"

namespace htamp::task {

enum class SearchMode { EnforcedHillClimbing, BestFirst };

struct PlannerOptions {
  SearchMode mode = SearchMode::EnforcedHillClimbing;
  Deadline deadline;
  TransitionValidator* validator = nullptr;
  bool goal_agenda = true;  // used only with a heuristic that supports other goals
};

struct PlannerResult {
  SearchResult result;   // statistics summed over both searches
  bool used_fallback = false;
};

PlannerResult plan_with_ff_strategy(const Task& task, Heuristic& heuristic, const State& start, const PlannerOptions& options);

}  // namespace htamp::task
