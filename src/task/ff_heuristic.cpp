#include "task/ff_heuristic.h"

#include <algorithm>
#include <limits>

namespace htamp::task {

FfHeuristic::FfHeuristic(const Task& task)
    : task_(task),
      graph_(task),
      is_subgoal_(task.num_facts(), 0),
      marked_at_(task.num_facts(), -1),
      selected_level_(task.num_actions(), -1) {}

Evaluation FfHeuristic::evaluate(const State& s) { return evaluate_towards(s, task_.goal); }

Evaluation FfHeuristic::evaluate_towards(const State& s, const std::vector<FactId>& goal) {
  Evaluation e;
  if (!graph_.build(s, goal)) {
    e.dead_end = true;
    return e;
  }
  int levels = graph_.num_levels();
  if (static_cast<int>(goals_at_.size()) < levels) goals_at_.resize(levels);
  for (int i = 0; i < levels; ++i) goals_at_[i].clear();
  std::vector<FactId> touched;  // facts whose scratch marks must be cleared afterwards

  auto add_subgoal = [&](FactId f) {
    int level = graph_.fact_level(f);
    if (level == 0 || is_subgoal_[f]) return;
    is_subgoal_[f] = 1;
    touched.push_back(f);
    goals_at_[level].push_back(f);
  };
  for (FactId g : goal) add_subgoal(g);

  e.relaxed_plan.layers.assign(levels > 1 ? levels - 1 : 0, {});
  std::vector<ActionId> selected_actions;
  const auto& ops = graph_.operators();
  for (int level = levels - 1; level >= 1; --level) {
    // goals_at_[level] may grow while we iterate? No: preconditions of achievers at level-1 have
    // levels <= level-1, so they land in lower buckets.
    for (size_t k = 0; k < goals_at_[level].size(); ++k) {
      FactId g = goals_at_[level][k];
      int mark = marked_at_[g];
      if (mark >= 0 && (mark == level || mark == level + 1)) continue;  // already true at this level
      int best = -1;
      int best_difficulty = std::numeric_limits<int>::max();
      for (int op : graph_.achievers(g)) {
        if (graph_.operator_level(op) != level - 1) continue;
        int difficulty = 0;
        for (FactId p : ops[op].pre) difficulty += graph_.fact_level(p);
        if (difficulty < best_difficulty) {
          best_difficulty = difficulty;
          best = op;
        }
      }
      // An achiever at level-1 always exists: that is how g got its first level.
      const RelaxedOperator& chosen = ops[best];
      for (FactId p : chosen.pre) add_subgoal(p);
      for (FactId f : chosen.add) {
        if (marked_at_[f] < 0) touched.push_back(f);
        marked_at_[f] = level;  // true at level and level-1
      }
      if (selected_level_[chosen.action] != level - 1) {
        if (selected_level_[chosen.action] < 0) selected_actions.push_back(chosen.action);
        selected_level_[chosen.action] = level - 1;
        e.relaxed_plan.layers[level - 1].push_back(chosen.action);
        ++e.h;
      }
    }
  }
  // Helpful actions: applicable now, with an effect adding a level-1 subgoal.
  if (levels > 1) {
    for (int op : graph_.operators_at(0)) {
      for (FactId f : ops[op].add)
        if (is_subgoal_[f] && graph_.fact_level(f) == 1) {
          e.helpful_actions.push_back(ops[op].action);
          break;
        }
    }
    std::sort(e.helpful_actions.begin(), e.helpful_actions.end());
    e.helpful_actions.erase(std::unique(e.helpful_actions.begin(), e.helpful_actions.end()), e.helpful_actions.end());
  }
  for (auto& layer : e.relaxed_plan.layers) std::sort(layer.begin(), layer.end());
  for (FactId f : touched) {
    is_subgoal_[f] = 0;
    marked_at_[f] = -1;
  }
  for (ActionId a : selected_actions) selected_level_[a] = -1;
  return e;
}

}  // namespace htamp::task
