// Relaxed reachability from a state, optionally without the operators that add one fact: the test
// behind fact landmarks ("without L the goal is relaxed-unreachable") and their orderings.
//
// Cheaper than a RelaxedPlanningGraph build (no levels, no goal test), and it can tell which
// achievers of the excluded fact were possible before it: its *first achievers*.
#pragma once

#include <vector>

#include "task/relaxed_planning_graph.h"
#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

class RelaxedExploration {
 public:
  explicit RelaxedExploration(const Task& task);

  // Marks every fact relaxed-reachable from `start`, never applying an operator that adds
  // `excluded` (< 0: exclude nothing).
  void explore(const State& start, FactId excluded = -1);
  bool reached(FactId f) const { return reached_[f]; }

  // After explore(start, f): the relaxed operators adding f whose preconditions were all reached,
  // i.e. those that can make f true for the first time.
  std::vector<int> first_achievers(FactId f) const;

  const RelaxedPlanningGraph& graph() const { return graph_; }

 private:
  RelaxedPlanningGraph graph_;  // for its operators and achiever lists only
  std::vector<std::vector<int>> pre_of_;
  std::vector<int> counter_;
  std::vector<char> reached_;
};

}  // namespace htamp::task
