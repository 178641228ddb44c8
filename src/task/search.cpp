#include "task/search.h"

namespace htamp::task {

const char* to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved:
      return "solved";
    case SearchStatus::Unsolvable:
      return "unsolvable";
    case SearchStatus::Failed:
      return "failed";
    case SearchStatus::Timeout:
      return "timeout";
  }
  return "?";
}

std::vector<ActionId> plan_without_auxiliary(const Task& task, const std::vector<ActionId>& plan) {
  std::vector<ActionId> out;
  for (ActionId a : plan)
    if (!task.actions[a].auxiliary) out.push_back(a);
  return out;
}

}  // namespace htamp::task

#include "task/successor.h"

namespace htamp::task {

Evaluation evaluate_and_learn(const Task& task, Heuristic& h, State& s, const std::vector<FactId>& goal,
                              SearchStatistics& stats) {
  ++stats.evaluated;
  Evaluation e = &goal == &task.goal ? h.evaluate(s) : h.evaluate_towards(s, goal);
  add_facts(task, s, e.learned_facts);
  return e;
}

bool ForbiddenTransitions::contains(const State& s, ActionId a) const {
  for (const auto& [state, action] : items_)
    if (action == a && state == s) return true;
  return false;
}

}  // namespace htamp::task
