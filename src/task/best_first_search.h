// Greedy best-first search on h, complete: FF's fall-back when enforced hill-climbing fails, and a
// search mode of its own.
//
// Lazy evaluation (a node is evaluated when it is taken from the open list; its successors enter
// with its h), a closed list of hashed bit-set states, and optionally a second open list with only
// the successors reached by helpful actions, alternated with the first and boosted whenever h
// improves. Optionally (use_landmarks) the landmark-count heuristic (landmarks.h) guides two more
// open lists, alternated with h_FF's as in LAMA; h_FF still detects dead ends. Optionally
// (use_novelty) one more list orders the successors by their parent's novelty among the states
// of equal h_FF (novelty.h), then by h_FF, so plateaus are explored breadth-wise. Ties are broken
// first-in first-out, so the search is deterministic. When the open lists run empty, the task is
// proven unsolvable.
#pragma once

#include "task/deadline.h"
#include "task/heuristic.h"
#include "task/search.h"

namespace htamp::task {

class PatternDeadEnds;

struct BestFirstOptions {
  bool use_helpful_actions = true;
  bool use_landmarks = false;
  // A further open list (novelty.h): successors ordered by their parent's novelty among the evaluated
  // states with the same h_FF, then by h_FF; it explores plateaus where h_FF alone circles.
  bool use_novelty = false;
  std::vector<std::vector<FactId>> goal_agenda;  // orders the goal landmarks (landmarks.h); may be empty
  int preferred_boost = 1000;
  Deadline deadline;
  TransitionValidator* validator = nullptr;  // optional, see search.h
  long max_states = 30'000'000;              // memory guard: stop (Failed) beyond this many states
  // Dead ends the relaxation misses: each expanded state is also checked by h^2 (h2_pruning.h), on
  // tasks with at most `h2_max_facts` facts and none of them dynamic. The check is dropped, for the
  // rest of the search, when the first `h2_probe` checks find no dead end (deterministic: it
  // depends on the states searched, not on time).
  bool h2_dead_ends = true;
  int h2_max_facts = 1000;
  long h2_probe = 200;
  // Aim at this conjunction instead of the task's goal; empty: the task's goal. With another goal,
  // an exhausted search proves nothing about the task (the result is then Failed).
  std::vector<FactId> goal;
  // States these projections prove dead ends (for the task's goal) are not expanded; optional.
  const PatternDeadEnds* pattern_dead_ends = nullptr;
};

SearchResult greedy_best_first_search(const Task& task, Heuristic& heuristic, const State& start,
                                      const BestFirstOptions& options);

}  // namespace htamp::task
