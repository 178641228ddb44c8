// Greedy best-first search on h, complete: FF's fall-back when enforced hill-climbing fails, and a
// search mode of its own.
//
// Lazy evaluation (a node is evaluated when it is taken from an open list; its successors enter with
// its keys), a closed list of hashed bit-set states, and open lists composed from components
// (OpenListSpec: a key, and whether the list takes only successors by helpful actions), alternated as
// in LAMA, the preferred lists boosted whenever a key improves. Keys: h_FF; the landmark count
// (landmarks.h; h_FF still detects dead ends); the parent's novelty among the states of equal h_FF
// (novelty.h), then h_FF, which explores plateaus breadth-wise. Ties are broken first-in first-out, so
// the search is deterministic. When the open lists run empty, the task is proven unsolvable.
#pragma once

#include "task/deadline.h"
#include "task/heuristic.h"
#include "task/search.h"

namespace htamp::task {

class PatternDeadEnds;

// What an open list orders its successors by (the keys of their parent).
enum class OpenListKey {
  FfHeuristic,    // h_FF
  LandmarkCount,  // landmarks not yet reached (landmarks.h); no entries on a task with no landmarks
  NoveltyThenFf,  // novelty among the evaluated states with the same h_FF, then h_FF (novelty.h)
};

// One open list: its key, and whether it takes only the successors by helpful actions (a preferred
// list: taken from first on ties and boosted by BestFirstOptions::preferred_boost on progress).
struct OpenListSpec {
  OpenListKey key = OpenListKey::FfHeuristic;
  bool preferred = false;
};

// Does one of the lists order by `key`?
bool uses_key(const std::vector<OpenListSpec>& lists, OpenListKey key);

// FF's fall-back search: h_FF over all successors and over those by helpful actions.
std::vector<OpenListSpec> ff_open_lists();
// LAMA's alternation: FF's lists and the landmark count's two, then (with `novelty`) the novelty list.
std::vector<OpenListSpec> lama_open_lists(bool novelty);

struct BestFirstOptions {
  std::vector<OpenListSpec> open_lists = ff_open_lists();  // at least one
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
