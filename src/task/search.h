// What the searches share: their result, statistics, and the hook through which real execution
// (motion planning in HTAMP) can refuse a transition the search chose.
//
// A TransitionValidator is asked about every transition the search commits to (EHC: each action of
// an improving path, in order; best-first: each node's incoming action when the node is taken from
// the open list). If it refuses, it names facts that hold in the source state (e.g. UnReach(arm, q),
// isCrit(o, q) from a failed motion query); the search adds them to that state (set_fact),
// re-evaluates it and resumes from the updated state. A refusal that adds no new fact forbids that
// action in that state.
#pragma once

#include <vector>

#include "core/stopwatch.h"
#include "task/deadline.h"
#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

enum class SearchStatus {
  Solved,
  Unsolvable,  // proven: the search space (or its relaxation) has no goal state
  Failed,      // an incomplete search (EHC) gave up; nothing is proven
  Timeout,
};

const char* to_string(SearchStatus s);

struct SearchStatistics {
  long expanded = 0;
  long evaluated = 0;
  long generated = 0;
  long rejected_transitions = 0;
  double seconds = 0;

  SearchStatistics& operator+=(const SearchStatistics& o) {
    expanded += o.expanded;
    evaluated += o.evaluated;
    generated += o.generated;
    rejected_transitions += o.rejected_transitions;
    seconds += o.seconds;
    return *this;
  }
};

struct SearchResult {
  SearchStatus status = SearchStatus::Failed;
  std::vector<ActionId> plan;  // auxiliary actions included; see plan_without_auxiliary
  State end_state;             // when solved: the state the plan reaches (with learned facts)
  SearchStatistics statistics;
};

struct TransitionCheck {
  bool accepted = true;
  std::vector<FactId> facts_to_add;  // to the source state, when refused
};

class TransitionValidator {
 public:
  virtual ~TransitionValidator() = default;
  virtual TransitionCheck check(const State& from, ActionId action, const State& to) = 0;
};

std::vector<ActionId> plan_without_auxiliary(const Task& task, const std::vector<ActionId>& plan);

// Stamps a search result with its status and the time since construction.
class SearchClock {
 public:
  SearchResult finish(SearchResult& result, SearchStatus status) const {
    result.status = status;
    result.statistics.seconds = watch_.seconds();
    return result;
  }
  // Runs `search` (it returns the status) and stamps the result; an expired deadline is a Timeout.
  template <class Search>
  SearchResult run(SearchResult& result, Search&& search) const {
    try {
      return finish(result, search());
    } catch (const TimeoutError&) {
      return finish(result, SearchStatus::Timeout);
    }
  }

 private:
  Stopwatch watch_;
};

}  // namespace htamp::task

#include "task/heuristic.h"

namespace htamp::task {

// Evaluates `s` towards `goal` and adds the facts the heuristic learned to it (so `s` may change).
Evaluation evaluate_and_learn(const Task& task, Heuristic& h, State& s, const std::vector<FactId>& goal,
                              SearchStatistics& stats);

// Transitions a validator refused without naming a fact: never tried again.
class ForbiddenTransitions {
 public:
  bool contains(const State& s, ActionId a) const;
  void add(const State& s, ActionId a) { items_.emplace_back(s, a); }
  bool empty() const { return items_.empty(); }

 private:
  std::vector<std::pair<State, ActionId>> items_;
};

}  // namespace htamp::task
