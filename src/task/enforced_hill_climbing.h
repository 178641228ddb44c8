// FF's enforced hill-climbing: from the current state, a breadth-first search (over helpful actions
// only, by default) for a strictly better state; commit the path to it and repeat. Gives up (Failed)
// when a breadth-first search exhausts its space without improvement; proves nothing then, except
// when the start state itself is a relaxed dead end (Unsolvable).
//
// Successors are tried in the order of the helpful-action list (sorted by action id) and breadth-first
// in FIFO order, so the result is deterministic.
#pragma once

#include "task/deadline.h"
#include "task/heuristic.h"
#include "task/search.h"

namespace htamp::task {

struct EhcOptions {
  bool helpful_actions_only = true;
  // FF's added-goal deletion: drop a successor that achieved a goal which its own relaxed plan
  // deletes again (that goal was achieved too early).
  bool added_goal_deletion = true;
  Deadline deadline;
  TransitionValidator* validator = nullptr;  // optional, see search.h
  long max_states_per_iteration = 20'000'000;
  long max_evaluations = 0;  // 0: unlimited; beyond it the search gives up (Failed)
  // A breadth-first plateau search that evaluates more states than this gives up (Failed): on
  // large plateaus, complete best-first search is the better tool. 0: unlimited (pure FF).
  long max_plateau_evaluations = 0;
  // Aim at this conjunction instead of the task's goal (an agenda entry); empty: the task's goal.
  std::vector<FactId> goal;
};

SearchResult enforced_hill_climbing(const Task& task, Heuristic& heuristic, const State& start, const EhcOptions& options);

}  // namespace htamp::task
