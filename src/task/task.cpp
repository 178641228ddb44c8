#include "task/task.h"

#include <algorithm>

namespace htamp::task {

std::string Task::fact_name(FactId f) const {
  const Fact& fact = facts[f];
  if (fact.predicate < 0) return "(goal-reached)";
  std::string s = fact.is_complement ? "(not-" : "(";
  s += predicate_names[fact.predicate];
  for (int o : fact.args) s += " " + object_names[o];
  return s + ")";
}

std::string Task::action_name(ActionId a) const {
  const GroundAction& action = actions[a];
  if (action.schema < 0) return "(reach-goal)";
  std::string s = "(" + schema_names[action.schema];
  for (int o : action.args) s += " " + object_names[o];
  return s + ")";
}

std::optional<FactId> Task::find_fact(const std::string& predicate, const std::vector<std::string>& args) const {
  for (FactId f = 0; f < num_facts(); ++f) {
    const Fact& fact = facts[f];
    if (fact.is_complement || fact.predicate < 0 || predicate_names[fact.predicate] != predicate) continue;
    if (fact.args.size() != args.size()) continue;
    bool same = true;
    for (size_t i = 0; i < args.size() && same; ++i) same = object_names[fact.args[i]] == args[i];
    if (same) return f;
  }
  return std::nullopt;
}

bool effect_falsifies(const Task& task, const std::vector<FactId>& add, const std::vector<FactId>& del, FactId f) {
  const Fact& fact = task.facts[f];
  if (fact.is_complement) return std::binary_search(add.begin(), add.end(), fact.complement);
  return std::binary_search(del.begin(), del.end(), f);
}

}  // namespace htamp::task
