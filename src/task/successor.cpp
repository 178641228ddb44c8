#include "task/successor.h"

#include <limits>

namespace htamp::task {

State initial_state(const Task& task) {
  State s(task.num_facts());
  for (FactId f : task.initial_facts) s.set(f);
  return s;
}

bool is_goal(const Task& task, const State& s) { return s.contains_all(task.goal); }

bool is_applicable(const Task& task, const State& s, ActionId a) { return s.contains_all(task.actions[a].pre); }

State apply(const Task& task, const State& s, ActionId a) {
  const GroundAction& action = task.actions[a];
  // Conditions are read from the old state, so decide which conditional effects fire first.
  thread_local std::vector<const ConditionalEffect*> fired;
  fired.clear();
  for (const ConditionalEffect& e : action.conditional)
    if (s.contains_all(e.condition)) fired.push_back(&e);
  State t = s;
  for (FactId f : action.del) t.reset(f);
  for (const ConditionalEffect* e : fired)
    for (FactId f : e->del) t.reset(f);
  for (FactId f : action.add) t.set(f);
  for (const ConditionalEffect* e : fired)
    for (FactId f : e->add) t.set(f);
  auto fix_complement = [&](FactId f) {
    FactId c = task.facts[f].complement;
    if (c >= 0) t.assign(c, !t.test(f));
  };
  for (FactId f : action.del) fix_complement(f);
  for (FactId f : action.add) fix_complement(f);
  for (const ConditionalEffect* e : fired) {
    for (FactId f : e->del) fix_complement(f);
    for (FactId f : e->add) fix_complement(f);
  }
  return t;
}

void set_fact(const Task& task, State& s, FactId f, bool value) {
  const Fact& fact = task.facts[f];
  if (fact.is_complement) {
    set_fact(task, s, fact.complement, !value);
    return;
  }
  s.assign(f, value);
  if (fact.complement >= 0) s.assign(fact.complement, !value);
}

void add_facts(const Task& task, State& s, const std::vector<FactId>& facts) {
  for (FactId f : facts) set_fact(task, s, f, true);
}

SuccessorGenerator::SuccessorGenerator(const Task& task) : task_(task), filed_under_(task.num_facts()) {
  std::vector<int> uses(task.num_facts(), 0);
  for (const GroundAction& a : task.actions)
    for (FactId f : a.pre) ++uses[f];
  for (ActionId a = 0; a < task.num_actions(); ++a) {
    const std::vector<FactId>& pre = task.actions[a].pre;
    if (pre.empty()) {
      without_precondition_.push_back(a);
      continue;
    }
    FactId best = pre[0];
    for (FactId f : pre)
      if (uses[f] < uses[best]) best = f;
    filed_under_[best].push_back(a);
  }
}

void SuccessorGenerator::applicable_actions(const State& s, std::vector<ActionId>& out) const {
  out.clear();
  out.insert(out.end(), without_precondition_.begin(), without_precondition_.end());
  const std::vector<uint64_t>& words = s.words();
  for (size_t w = 0; w < words.size(); ++w) {
    uint64_t bits = words[w];
    while (bits) {
      int f = static_cast<int>(w * 64) + __builtin_ctzll(bits);
      bits &= bits - 1;
      for (ActionId a : filed_under_[f])
        if (s.contains_all(task_.actions[a].pre)) out.push_back(a);
    }
  }
}

}  // namespace htamp::task
