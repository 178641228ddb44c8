#include "task/goal_agenda.h"

#include <algorithm>
#include <functional>

#include "task/successor.h"
#include "task/relaxed_planning_graph.h"

namespace htamp::task {

namespace {

// Relaxed reachability restricted to the operators that do not delete a protected fact.
class ProtectedReachability {
 public:
  explicit ProtectedReachability(const Task& task) : task_(task), graph_(task) {
    const auto& ops = graph_.operators();
    deletes_.resize(ops.size());
    for (size_t i = 0; i < ops.size(); ++i) {
      const GroundAction& a = task.actions[ops[i].action];
      deletes_[i] = a.del;
      if (ops[i].effect >= 0) {
        const std::vector<FactId>& more = a.conditional[ops[i].effect].del;
        deletes_[i].insert(deletes_[i].end(), more.begin(), more.end());
      }
      std::sort(deletes_[i].begin(), deletes_[i].end());
    }
    reached_.assign(task.num_facts(), 0);
    counter_.assign(ops.size(), 0);
    precondition_of_.resize(task.num_facts());
    for (size_t i = 0; i < ops.size(); ++i)
      for (FactId f : ops[i].pre) precondition_of_[f].push_back(static_cast<int>(i));
  }

  const std::vector<FactId>& deletes(int op) const { return deletes_[op]; }
  const RelaxedPlanningGraph& graph() const { return graph_; }

  // Is `target` reachable from `facts` without deleting `kept`?
  bool reachable(const std::vector<FactId>& facts, FactId kept, FactId target) {
    const auto& ops = graph_.operators();
    std::fill(reached_.begin(), reached_.end(), 0);
    for (size_t i = 0; i < ops.size(); ++i) counter_[i] = static_cast<int>(ops[i].pre.size());
    std::vector<FactId> queue;
    auto reach = [&](FactId f) {
      if (!reached_[f]) {
        reached_[f] = 1;
        queue.push_back(f);
      }
    };
    std::vector<int> ready;
    for (size_t i = 0; i < ops.size(); ++i)
      if (ops[i].pre.empty()) ready.push_back(static_cast<int>(i));
    for (FactId f : facts) reach(f);
    size_t head = 0;
    while (true) {
      while (head < queue.size()) {
        FactId f = queue[head++];
        if (f == target) return true;
        for (int op : precondition_of_[f])
          if (--counter_[op] == 0) ready.push_back(op);
      }
      if (ready.empty()) return reached_[target];
      int op = ready.back();
      ready.pop_back();
      if (std::binary_search(deletes_[op].begin(), deletes_[op].end(), kept)) continue;
      for (FactId f : ops[op].add) reach(f);
    }
  }

 private:
  const Task& task_;
  RelaxedPlanningGraph graph_;
  std::vector<std::vector<FactId>> deletes_;
  std::vector<char> reached_;
  std::vector<int> counter_;
  std::vector<std::vector<int>> precondition_of_;
};

}  // namespace

std::vector<std::vector<FactId>> compute_goal_agenda(const Task& task, const State& start, Heuristic& heuristic,
                                                     const Deadline& deadline) {
  const std::vector<FactId>& goals = task.goal;
  size_t n = goals.size();
  std::vector<std::vector<FactId>> single{goals};
  if (n < 2) return single;
  // The test is quadratic in the goals, each a relaxed exploration: skip it when too expensive.
  double work = static_cast<double>(n) * static_cast<double>(n) * static_cast<double>(task.num_actions() + task.num_facts());
  if (work > 4e9) return single;

  ProtectedReachability reach(task);
  // Facts false (true) after achieving each goal: deleted (added) by every operator that adds it.
  std::vector<std::vector<FactId>> false_after(n), true_after(n);
  auto intersect = [](std::vector<FactId>& into, const std::vector<FactId>& other) {
    std::vector<FactId> both;
    std::set_intersection(into.begin(), into.end(), other.begin(), other.end(), std::back_inserter(both));
    into = std::move(both);
  };
  for (size_t b = 0; b < n; ++b) {
    bool first = true;
    for (int op : reach.graph().achievers(goals[b])) {
      const std::vector<FactId>& del = reach.deletes(op);
      const std::vector<FactId>& add = reach.graph().operators()[op].add;
      if (first) {
        false_after[b] = del;
        true_after[b] = add;
        first = false;
      } else {
        intersect(false_after[b], del);
        intersect(true_after[b], add);
      }
    }
  }
  std::vector<FactId> start_facts;
  for (FactId f = 0; f < task.num_facts(); ++f)
    if (start.test(f)) start_facts.push_back(f);

  // before[a] lists the goals b that a must precede.
  std::vector<std::vector<int>> before(n);
  for (size_t b = 0; b < n; ++b) {
    std::vector<FactId> facts;
    // A state where B was just achieved: the start with FF's relaxed plan for B executed, each
    // action's deletes and adds applied in plan order (preconditions not checked).
    deadline.check();
    Evaluation e = heuristic.evaluate_towards(start, {goals[b]});
    if (!e.dead_end) {
      State s = start;
      for (const std::vector<ActionId>& layer : e.relaxed_plan.layers)
        for (ActionId a : layer) {
          const GroundAction& action = task.actions[a];
          std::vector<const ConditionalEffect*> fired;
          for (const ConditionalEffect& c : action.conditional)
            if (s.contains_all(c.condition)) fired.push_back(&c);
          for (FactId f : action.del) set_fact(task, s, f, false);
          for (const ConditionalEffect* c : fired)
            for (FactId f : c->del) set_fact(task, s, f, false);
          for (FactId f : action.add) set_fact(task, s, f, true);
          for (const ConditionalEffect* c : fired)
            for (FactId f : c->add) set_fact(task, s, f, true);
        }
      set_fact(task, s, goals[b], true);
      for (FactId f = 0; f < task.num_facts(); ++f)
        if (s.test(f)) facts.push_back(f);
      for (size_t a = 0; a < n; ++a) {
        if (a == b) continue;
        if (!reach.reachable(facts, goals[b], goals[a])) before[a].push_back(static_cast<int>(b));
      }
      continue;
    }
    for (FactId f : start_facts) {
      if (std::binary_search(false_after[b].begin(), false_after[b].end(), f)) continue;
      if (task.facts[goals[b]].complement == f) continue;
      facts.push_back(f);
    }
    facts.push_back(goals[b]);
    facts.insert(facts.end(), true_after[b].begin(), true_after[b].end());
    for (FactId f : false_after[b])
      if (task.facts[f].complement >= 0) facts.push_back(task.facts[f].complement);
    for (size_t a = 0; a < n; ++a) {
      if (a == b) continue;
      if (!reach.reachable(facts, goals[b], goals[a])) before[a].push_back(static_cast<int>(b));
    }
  }

  // Strongly connected components (Tarjan), then depth of each component in the DAG.
  std::vector<int> index(n, -1), low(n, 0), component(n, -1);
  std::vector<char> on_stack(n, 0);
  std::vector<int> stack;
  int counter = 0, components = 0;
  std::function<void(int)> connect = [&](int v) {
    index[v] = low[v] = counter++;
    stack.push_back(v);
    on_stack[v] = 1;
    for (int w : before[v]) {
      if (index[w] < 0) {
        connect(w);
        low[v] = std::min(low[v], low[w]);
      } else if (on_stack[w]) {
        low[v] = std::min(low[v], index[w]);
      }
    }
    if (low[v] == index[v]) {
      while (true) {
        int w = stack.back();
        stack.pop_back();
        on_stack[w] = 0;
        component[w] = components;
        if (w == v) break;
      }
      ++components;
    }
  };
  for (size_t v = 0; v < n; ++v)
    if (index[v] < 0) connect(static_cast<int>(v));
  // Depth: longest chain of "must come before" leading to the component.
  std::vector<int> depth(components, 0);
  // Tarjan numbers components in reverse topological order of `before` edges (sinks first), so
  // sources have the highest numbers: relax from high to low.
  std::vector<std::vector<int>> members(components);
  for (size_t v = 0; v < n; ++v) members[component[v]].push_back(static_cast<int>(v));
  for (int c = components - 1; c >= 0; --c)
    for (int v : members[c])
      for (int w : before[v])
        if (component[w] != c) depth[component[w]] = std::max(depth[component[w]], depth[c] + 1);
  int max_depth = 0;
  for (int d : depth) max_depth = std::max(max_depth, d);
  std::vector<std::vector<FactId>> agenda(max_depth + 1);
  for (size_t v = 0; v < n; ++v) agenda[depth[component[v]]].push_back(goals[v]);
  for (auto& entry : agenda) std::sort(entry.begin(), entry.end());
  return agenda;
}

}  // namespace htamp::task
