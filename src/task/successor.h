// Applying ground actions to states, with PDDL semantics: every effect condition is evaluated in the
// state the action is applied to, all deletes happen before all adds (an atom both deleted and added
// stays true), and each complement fact ends up the negation of its fact.
#pragma once

#include <vector>

#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

State initial_state(const Task& task);
bool is_goal(const Task& task, const State& s);
bool is_applicable(const Task& task, const State& s, ActionId a);
State apply(const Task& task, const State& s, ActionId a);

// Sets a fact and keeps its complement consistent. This is how a caller adds what it learned
// (isCrit, UnReach, Infeas) to a state.
void set_fact(const Task& task, State& s, FactId f, bool value);
void add_facts(const Task& task, State& s, const std::vector<FactId>& facts);

// Lists the actions applicable in a state without testing every action: each action is filed
// under one of its preconditions (the one shared by fewest actions), and only the actions filed
// under true facts are tested. The order of the result is deterministic.
class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const Task& task);
  void applicable_actions(const State& s, std::vector<ActionId>& out) const;

 private:
  const Task& task_;
  std::vector<std::vector<ActionId>> filed_under_;  // by fact
  std::vector<ActionId> without_precondition_;
};

}  // namespace htamp::task
