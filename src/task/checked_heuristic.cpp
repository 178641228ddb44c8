#include "task/checked_heuristic.h"

#include "task/successor.h"

namespace htamp::task {

Evaluation CheckedRelaxedPlanHeuristic::evaluate_towards(const State& s, const std::vector<FactId>& goal) {
  State current = s;
  std::vector<FactId> learned;
  for (int updates = 0;; ++updates) {
    Evaluation e = base_.evaluate_towards(current, goal);
    e.learned_facts.insert(e.learned_facts.begin(), learned.begin(), learned.end());
    if (e.dead_end) return e;
    RelaxedPlanCheck check = checker_.check(current, e);
    if (check.accepted) return e;
    bool changed = false;
    for (FactId f : check.facts_to_add) {
      if (current.test(f)) continue;
      set_fact(task_, current, f, true);
      learned.push_back(f);
      changed = true;
    }
    if (!changed || updates >= max_updates_) {
      Evaluation dead;
      dead.dead_end = true;
      dead.learned_facts = learned;
      return dead;
    }
  }
}

}  // namespace htamp::task
