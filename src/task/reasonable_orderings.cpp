#include "task/reasonable_orderings.h"

#include <algorithm>

namespace htamp::task {

namespace {

// True if the achiever certainly makes g false (its action's unconditional effect, or its own effect).
bool certainly_deletes(const Task& task, const RelaxedOperator& op, FactId g) {
  const GroundAction& a = task.actions[op.action];
  if (effect_falsifies(task, a.add, a.del, g)) return true;
  return op.effect >= 0 && effect_falsifies(task, a.conditional[op.effect].add, a.conditional[op.effect].del, g);
}

}  // namespace

std::vector<FactId> landmarks_to_reach_before(const Task& task, const MutexTable& mutexes, RelaxedExploration& ex,
                                              const State& s, const std::vector<FactId>& goals,
                                              const std::vector<FactId>& keep, const Deadline& deadline) {
  if (!mutexes.computed() || goals.empty()) return {};
  const RelaxedPlanningGraph& graph = ex.graph();
  const auto& ops = graph.operators();
  ex.explore(s);
  for (FactId g : task.goal)
    if (!ex.reached(g)) return {};
  std::vector<char> is_goal(task.num_facts(), 0);
  for (FactId g : task.goal) is_goal[g] = 1;
  std::vector<FactId> candidates;
  for (FactId f = 0; f < task.num_facts(); ++f)
    if (!s.test(f) && !is_goal[f] && ex.reached(f)) candidates.push_back(f);

  // Cheap necessary condition first: g interferes with A only if A is mutex with g, or some
  // achiever of A needs a fact mutex with g or deletes g.
  auto may_interfere = [&](FactId a, FactId g) {
    if (mutexes.mutex(a, g)) return true;
    for (int op : graph.achievers(a)) {
      if (certainly_deletes(task, ops[op], g)) return true;
      for (FactId p : ops[op].pre)
        if (mutexes.mutex(p, g)) return true;
    }
    return false;
  };
  std::vector<FactId> suspects;
  for (FactId a : candidates) {
    bool kept_ok = std::none_of(keep.begin(), keep.end(), [&](FactId k) { return mutexes.mutex(a, k); });
    if (!kept_ok) continue;
    if (std::any_of(goals.begin(), goals.end(), [&](FactId g) { return may_interfere(a, g); })) suspects.push_back(a);
  }
  if (suspects.empty()) return {};

  // A goal that is needed before A (A unreachable without it) cannot have A ordered before it.
  std::vector<std::vector<char>> reachable_without_goal;
  for (FactId g : goals) {
    deadline.check();
    ex.explore(s, g);
    std::vector<char> r(task.num_facts(), 0);
    for (FactId a : suspects) r[a] = ex.reached(a);
    reachable_without_goal.push_back(std::move(r));
  }

  std::vector<FactId> found;
  std::vector<std::vector<FactId>> unreachable_without;  // per found landmark: suspects it precedes
  for (FactId a : suspects) {
    deadline.check();
    ex.explore(s, a);
    bool landmark = std::any_of(task.goal.begin(), task.goal.end(), [&](FactId g) { return !ex.reached(g); });
    if (!landmark) continue;
    std::vector<int> firsts = ex.first_achievers(a);
    if (firsts.empty()) continue;
    // Facts every first achiever needs (greedy-necessary before A).
    std::vector<FactId> needed = ops[firsts[0]].pre;
    for (size_t k = 1; k < firsts.size(); ++k) {
      std::vector<FactId> both;
      std::set_intersection(needed.begin(), needed.end(), ops[firsts[k]].pre.begin(), ops[firsts[k]].pre.end(),
                            std::back_inserter(both));
      needed = std::move(both);
    }
    bool ordered = false;
    for (size_t k = 0; k < goals.size() && !ordered; ++k) {
      FactId g = goals[k];
      // A needed for g itself (holding x for stack x y) is reached on the way to g anyway, and one
      // that cannot be reached before g is not ordered before it.
      if (!ex.reached(g) || !reachable_without_goal[k][a]) continue;
      bool interferes = mutexes.mutex(a, g) ||
                        std::any_of(needed.begin(), needed.end(), [&](FactId c) { return mutexes.mutex(c, g); }) ||
                        std::all_of(firsts.begin(), firsts.end(),
                                    [&](int op) { return certainly_deletes(task, ops[op], g); });
      ordered = interferes;
    }
    if (!ordered) continue;
    found.push_back(a);
    std::vector<FactId> after;
    for (FactId b : suspects)
      if (b != a && !ex.reached(b)) after.push_back(b);
    unreachable_without.push_back(std::move(after));
  }

  // Topological order: a landmark before those that need it; ties (and cycles) by fact id.
  const size_t m = found.size();
  std::vector<int> indegree(m, 0);
  std::vector<std::vector<int>> successors(m);
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < m; ++j)
      if (i != j && std::binary_search(unreachable_without[i].begin(), unreachable_without[i].end(), found[j])) {
        successors[i].push_back(static_cast<int>(j));
        ++indegree[j];
      }
  std::vector<FactId> order;
  std::vector<char> done(m, 0);
  while (order.size() < m) {
    int pick = -1;
    for (size_t i = 0; i < m && pick < 0; ++i)
      if (!done[i] && indegree[i] == 0) pick = static_cast<int>(i);
    if (pick < 0)  // a cycle: take the first remaining one
      for (size_t i = 0; i < m && pick < 0; ++i)
        if (!done[i]) pick = static_cast<int>(i);
    done[pick] = 1;
    order.push_back(found[pick]);
    for (int j : successors[pick]) --indegree[j];
  }
  return order;
}

}  // namespace htamp::task
