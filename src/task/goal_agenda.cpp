#include "task/goal_agenda.h"

#include <algorithm>

#include "task/relaxed_planning_graph.h"

namespace htamp::task {

std::vector<std::vector<FactId>> compute_goal_agenda(const Task& task) {
  const std::vector<FactId>& goals = task.goal;
  const int n = static_cast<int>(goals.size());
  if (n < 2 || n > 2000) return {goals};

  // Operators as in the relaxation (one per action part), with their deletes.
  RelaxedPlanningGraph graph(task);
  const auto& ops = graph.operators();
  std::vector<std::vector<FactId>> deletes(ops.size());
  std::vector<std::vector<int>> deleters(task.num_facts());
  std::vector<std::vector<int>> users(task.num_facts());  // operators with the fact as precondition
  for (size_t i = 0; i < ops.size(); ++i) {
    const GroundAction& a = task.actions[ops[i].action];
    deletes[i] = a.del;
    if (ops[i].effect >= 0) {
      const auto& more = a.conditional[ops[i].effect].del;
      deletes[i].insert(deletes[i].end(), more.begin(), more.end());
    }
    // Deleting f also deletes its complement's truth: treat "not-f" deleted by adders of f.
    for (FactId f : ops[i].add)
      if (task.facts[f].complement >= 0 && !task.facts[f].is_complement) deletes[i].push_back(task.facts[f].complement);
    std::sort(deletes[i].begin(), deletes[i].end());
    deletes[i].erase(std::unique(deletes[i].begin(), deletes[i].end()), deletes[i].end());
    for (FactId f : deletes[i]) deleters[f].push_back(static_cast<int>(i));
    for (FactId f : ops[i].pre) users[f].push_back(static_cast<int>(i));
  }

  // False set of each goal: deleted by every operator that achieves it.
  std::vector<std::vector<FactId>> false_set(n);
  for (int b = 0; b < n; ++b) {
    bool first = true;
    for (int op : graph.achievers(goals[b])) {
      if (first) {
        false_set[b] = deletes[op];
        first = false;
      } else {
        std::vector<FactId> both;
        std::set_intersection(false_set[b].begin(), false_set[b].end(), deletes[op].begin(), deletes[op].end(),
                              std::back_inserter(both));
        false_set[b] = std::move(both);
      }
    }
  }

  // before[a][b]: goal a must be achieved before goal b.
  std::vector<std::vector<char>> before(n, std::vector<char>(n, 0));
  std::vector<char> enabled(ops.size(), 1);
  std::vector<int> disabled;
  for (int b = 0; b < n; ++b) {
    for (int op : deleters[goals[b]]) disabled.push_back(op);
    for (FactId f : false_set[b])
      for (int op : users[f]) disabled.push_back(op);
    for (int op : disabled) enabled[op] = 0;
    auto achievable_in_one_step = [&](FactId f) {
      for (int op : graph.achievers(f))
        if (enabled[op]) return true;
      return false;
    };
    for (int a = 0; a < n; ++a) {
      if (a == b) continue;
      bool possible = false;
      for (int op : graph.achievers(goals[a])) {
        if (!enabled[op]) continue;
        bool all = true;
        for (FactId p : ops[op].pre)
          if (!achievable_in_one_step(p)) {
            all = false;
            break;
          }
        if (all) {
          possible = true;
          break;
        }
      }
      if (!possible) before[a][b] = 1;
    }
    for (int op : disabled) enabled[op] = 1;
    disabled.clear();
  }

  // Transitive closure, then degree = orderings into the goal minus orderings out of it.
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      if (before[i][k])
        for (int j = 0; j < n; ++j)
          if (before[k][j]) before[i][j] = 1;
  std::vector<int> degree(n, 0), hits(n, 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && before[i][j]) {
        --degree[i];
        ++degree[j];
        ++hits[i];
        ++hits[j];
      }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    bool free_x = hits[x] == 0, free_y = hits[y] == 0;
    if (free_x != free_y) return free_y;  // unordered goals at the end
    return degree[x] < degree[y];
  });
  std::vector<std::vector<FactId>> agenda;
  for (size_t k = 0; k < order.size(); ++k) {
    int g = order[k];
    bool new_entry = k == 0 || (hits[g] == 0) != (hits[order[k - 1]] == 0) || degree[g] != degree[order[k - 1]];
    if (new_entry) agenda.emplace_back();
    agenda.back().push_back(goals[g]);
  }
  for (auto& entry : agenda) std::sort(entry.begin(), entry.end());
  return agenda;
}

std::vector<std::vector<FactId>> compute_goal_layers(const Task& task) {
  const std::vector<FactId>& goals = task.goal;
  const int n = static_cast<int>(goals.size());
  if (n < 2 || n > 2000) return {goals};
  RelaxedPlanningGraph graph(task);
  const auto& ops = graph.operators();
  // needs[a][b]: every achiever of goal b has goal a among its preconditions.
  std::vector<std::vector<char>> needs(n, std::vector<char>(n, 0));
  for (int b = 0; b < n; ++b) {
    const auto& achievers = graph.achievers(goals[b]);
    if (achievers.empty()) continue;
    for (int a = 0; a < n; ++a)
      needs[a][b] = a != b && std::all_of(achievers.begin(), achievers.end(), [&](int op) {
                      return std::find(ops[op].pre.begin(), ops[op].pre.end(), goals[a]) != ops[op].pre.end();
                    });
  }
  // A goal's layer: its longest chain of goals it needs (at most n rounds; a cycle stops at n).
  std::vector<int> layer(n, 0);
  for (int round = 0; round < n; ++round) {
    bool changed = false;
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a)
        if (needs[a][b] && layer[a] + 1 > layer[b] && layer[a] + 1 < n) {
          layer[b] = layer[a] + 1;
          changed = true;
        }
    if (!changed) break;
  }
  std::vector<std::vector<FactId>> agenda(*std::max_element(layer.begin(), layer.end()) + 1);
  for (int g = 0; g < n; ++g) agenda[layer[g]].push_back(goals[g]);
  for (auto& entry : agenda) std::sort(entry.begin(), entry.end());
  agenda.erase(std::remove_if(agenda.begin(), agenda.end(), [](const auto& e) { return e.empty(); }), agenda.end());
  return agenda;
}

}  // namespace htamp::task
