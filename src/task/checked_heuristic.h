// A heuristic that asks an outside reasoner to check each relaxed plan, and recomputes after adding
// the facts the reasoner found (the paper's Algorithm 2: RPG, relaxed geometric reasoning, UpdateState,
// RPG again, at most max_updates times).
//
// The geometric heuristic of HTAMP implements RelaxedPlanChecker: it walks the relaxed plan layers in
// order, tries to find geometry for each relaxed action, and on failure returns the blocking facts
// (isCrit(o, q), UnReach(arm, q), Infeas(pos, o)). Those facts are returned to the search as learned
// facts of the evaluated state, so the search keeps them in the state.
#pragma once

#include <vector>

#include "task/heuristic.h"

namespace htamp::task {

struct RelaxedPlanCheck {
  bool accepted = true;
  std::vector<FactId> facts_to_add;  // when rejected: facts to make true before recomputing
};

class RelaxedPlanChecker {
 public:
  virtual ~RelaxedPlanChecker() = default;
  // `s` is the state the relaxed plan starts from (with all facts added so far).
  virtual RelaxedPlanCheck check(const State& s, const Evaluation& relaxed) = 0;
};

class CheckedRelaxedPlanHeuristic : public Heuristic {
 public:
  // `base` computes the relaxed plans (normally FfHeuristic); both must outlive this object.
  CheckedRelaxedPlanHeuristic(const Task& task, Heuristic& base, RelaxedPlanChecker& checker, int max_updates)
      : task_(task), base_(base), checker_(checker), max_updates_(max_updates) {}

  // A rejection that adds nothing new, or more than max_updates rejections, makes the state a dead end.
  Evaluation evaluate(const State& s) override { return evaluate_towards(s, task_.goal); }
  Evaluation evaluate_towards(const State& s, const std::vector<FactId>& goal) override;
  bool supports_other_goals() const override { return base_.supports_other_goals(); }
  std::string name() const override { return "checked-" + base_.name(); }

 private:
  const Task& task_;
  Heuristic& base_;
  RelaxedPlanChecker& checker_;
  int max_updates_;
};

}  // namespace htamp::task
