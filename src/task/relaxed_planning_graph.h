// The delete relaxation of a Task, explored FF-style: a counter per relaxed operator, a first level
// per fact, layer by layer from a state until the goal is reached or nothing new is added.
//
// Shared base of the relaxation heuristics (FF here; a geometric heuristic builds on FF): it knows
// nothing about how a relaxed plan is chosen.
//
// A relaxed operator is the unconditional part of an action, or one of its conditional effects (its
// precondition is the action's plus the effect condition). It adds the action's (effect's) adds and
// the complements of its deletes, since deleting f makes "not-f" true.
#pragma once

#include <vector>

#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

struct RelaxedOperator {
  ActionId action = -1;
  int effect = -1;  // -1: the unconditional part; else index into the action's conditional effects
  std::vector<FactId> pre;
  std::vector<FactId> add;
};

class RelaxedPlanningGraph {
 public:
  static constexpr int kUnreached = -1;

  explicit RelaxedPlanningGraph(const Task& task);

  // Builds the graph from `s`; true if every goal fact was reached. Stops at the first level that
  // contains all goals.
  bool build(const State& s, const std::vector<FactId>& goal);

  int fact_level(FactId f) const { return fact_level_[f]; }
  int operator_level(int op) const { return op_level_[op]; }
  int num_levels() const { return num_levels_; }  // facts have levels 0 .. num_levels()-1

  const Task& task() const { return task_; }
  const std::vector<RelaxedOperator>& operators() const { return operators_; }
  const std::vector<int>& achievers(FactId f) const { return achievers_[f]; }
  // Operators scheduled at a level, in the order they became applicable.
  const std::vector<int>& operators_at(int level) const { return scheduled_[level]; }

 private:
  const Task& task_;
  std::vector<RelaxedOperator> operators_;
  std::vector<std::vector<int>> precondition_of_;  // fact -> operators needing it
  std::vector<std::vector<int>> achievers_;        // fact -> operators adding it
  std::vector<int> initial_counter_;
  std::vector<int> without_precondition_;

  std::vector<int> fact_level_;
  std::vector<int> op_level_;
  std::vector<int> counter_;
  std::vector<std::vector<int>> scheduled_;
  int num_levels_ = 0;
};

}  // namespace htamp::task
