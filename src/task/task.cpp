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
  return FactIndex(*this).find(predicate, args);
}

FactIndex::FactIndex(const Task& task) {
  for (size_t p = 0; p < task.predicate_names.size(); ++p) predicates_.emplace(task.predicate_names[p], static_cast<int>(p));
  for (size_t o = 0; o < task.object_names.size(); ++o) objects_.emplace(task.object_names[o], static_cast<int>(o));
  std::vector<int> key;
  for (FactId f = 0; f < task.num_facts(); ++f) {
    const Fact& fact = task.facts[f];
    if (fact.is_complement || fact.predicate < 0) continue;
    key.assign(1, fact.predicate);
    key.insert(key.end(), fact.args.begin(), fact.args.end());
    facts_.emplace(key, f);  // the first fact of a name, as a scan in fact order finds it
  }
}

std::optional<FactId> FactIndex::find(const std::string& predicate, const std::vector<std::string>& args) const {
  auto p = predicates_.find(predicate);
  if (p == predicates_.end()) return std::nullopt;
  std::vector<int> key{p->second};
  for (const std::string& a : args) {
    auto o = objects_.find(a);
    if (o == objects_.end()) return std::nullopt;
    key.push_back(o->second);
  }
  auto f = facts_.find(key);
  if (f == facts_.end()) return std::nullopt;
  return f->second;
}

bool effect_falsifies(const Task& task, const std::vector<FactId>& add, const std::vector<FactId>& del, FactId f) {
  const Fact& fact = task.facts[f];
  if (fact.is_complement) return std::binary_search(add.begin(), add.end(), fact.complement);
  return std::binary_search(del.begin(), del.end(), f);
}

}  // namespace htamp::task
