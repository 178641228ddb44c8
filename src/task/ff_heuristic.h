// FF's heuristic (Hoffmann & Nebel 2001): a relaxed plan extracted backwards from the relaxed
// planning graph, goals placed at their first level, achievers chosen at the level just below with
// the least difficulty (sum of the levels of their preconditions), facts added by chosen achievers
// marked true at that level and the one below (so NOOPs are preferred), h = number of actions in the
// relaxed plan (an action counted once per level). Helpful actions: actions applicable in the state
// with an effect adding a subgoal of level 1.
#pragma once

#include <vector>

#include "task/heuristic.h"
#include "task/relaxed_planning_graph.h"

namespace htamp::task {

class FfHeuristic : public Heuristic {
 public:
  explicit FfHeuristic(const Task& task);

  Evaluation evaluate(const State& s) override;
  std::string name() const override { return "ff"; }

  // The same for any conjunction of facts as goal (an agenda entry, a subgoal of a geometric heuristic).
  Evaluation evaluate_towards(const State& s, const std::vector<FactId>& goal) override;
  bool supports_other_goals() const override { return true; }

  const RelaxedPlanningGraph& graph() const { return graph_; }

 private:
  const Task& task_;
  RelaxedPlanningGraph graph_;
  std::vector<std::vector<FactId>> goals_at_;  // subgoals by level
  std::vector<char> is_subgoal_;
  // Smallest level i whose chosen achievers (at i-1) added the fact, or -1: the fact then counts as
  // true at levels i and i-1.
  std::vector<int> marked_at_;
  std::vector<int> selected_level_;  // per action: level it was last selected at, or -1
};

}  // namespace htamp::task
