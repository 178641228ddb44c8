// The heuristic plug-in interface, and what an evaluation hands back to the search.
//
// Extension points for HTAMP (the geometric heuristic of the paper, §6, Algorithm 2):
//   * An Evaluation carries the relaxed plan as layers of ground action ids (layer 0 applicable in
//     the evaluated state), so a geometric reasoner can check the relaxed actions in order.
//   * A heuristic may learn facts about the state it evaluates (isCrit(o, q) when o blocks q, ...):
//     it returns them in `learned_facts`, and the search adds them to that state (set_fact) before
//     storing and expanding it. The h value and helpful actions refer to the updated state.
//   * CheckedRelaxedPlanHeuristic (checked_heuristic.h) is that loop, ready-made: FF's relaxed plan,
//     a RelaxedPlanChecker that accepts it or names facts to add, recompute.
//   * Failures when an action is really executed (motion planning) are reported to the search
//     through a TransitionValidator (search.h), which may add facts to the state and let the
//     search resume from it.
#pragma once

#include <string>
#include <vector>

#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

struct RelaxedPlan {
  std::vector<std::vector<ActionId>> layers;  // layers[i]: actions selected at RPG level i, sorted

  int size() const {
    int n = 0;
    for (const auto& l : layers) n += static_cast<int>(l.size());
    return n;
  }
};

struct Evaluation {
  bool dead_end = false;                  // no relaxed plan: the goal is unreachable from the state
  int h = 0;                              // meaningful when !dead_end
  std::vector<ActionId> helpful_actions;  // preferred operators, sorted by id
  RelaxedPlan relaxed_plan;
  std::vector<FactId> learned_facts;  // to be made true in the evaluated state by the search
};

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  // Towards the task's goal.
  virtual Evaluation evaluate(const State& s) = 0;
  // Towards a conjunction of facts (an entry of the goal agenda). A heuristic that cannot aim at
  // another goal keeps the default, and the planner then does not use a goal agenda with it.
  virtual Evaluation evaluate_towards(const State& s, const std::vector<FactId>& goal) {
    (void)goal;
    return evaluate(s);
  }
  virtual bool supports_other_goals() const { return false; }
  virtual std::string name() const = 0;
};

}  // namespace htamp::task
