#include "task/best_first_search.h"

#include <algorithm>
#include <chrono>
#include <queue>

#include "task/state_registry.h"
#include "task/successor.h"

namespace htamp::task {

namespace {

struct OpenEntry {
  int key;        // h of the parent
  long sequence;  // insertion order, for FIFO ties
  int parent;     // node id
  ActionId action;
};

struct Later {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    return a.key != b.key ? a.key > b.key : a.sequence > b.sequence;
  }
};

using OpenList = std::priority_queue<OpenEntry, std::vector<OpenEntry>, Later>;

struct Node {
  int parent;
  ActionId action;
};

}  // namespace

SearchResult greedy_best_first_search(const Task& task, Heuristic& heuristic, const State& start,
                                      const BestFirstOptions& options) {
  auto t0 = std::chrono::steady_clock::now();
  SearchResult result;
  SearchStatistics& stats = result.statistics;
  auto finish = [&](SearchStatus status) {
    result.status = status;
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };

  SuccessorGenerator successors(task);
  ForbiddenTransitions forbidden;
  StateRegistry registry(task.num_facts());
  std::vector<Node> nodes;
  OpenList open[2];  // 0: all successors, 1: successors by helpful actions
  long priority[2] = {0, 0};
  long sequence = 0;
  int best_h = -1;
  std::vector<ActionId> applicable;

  auto register_node = [&](const State& s, int parent, ActionId action) {
    auto [id, fresh] = registry.insert(s);
    if (fresh) nodes.push_back(Node{parent, action});
    return std::make_pair(id, fresh);
  };
  auto extract_plan = [&](int id) {
    for (int n = id; nodes[n].parent >= 0; n = nodes[n].parent) result.plan.push_back(nodes[n].action);
    std::reverse(result.plan.begin(), result.plan.end());
  };
  // Evaluates the node's state and puts its successors into the open lists; false on a dead end.
  auto expand = [&](State s, int id) {
    Evaluation e = evaluate_and_learn(task, heuristic, s, task.goal, stats);
    if (e.dead_end) return false;
    if (!e.learned_facts.empty()) {
      auto [updated, fresh] = registry.insert(s);
      if (fresh) nodes.push_back(nodes[id]);  // same path, more knowledge
      id = updated;
    }
    ++stats.expanded;
    if (best_h < 0 || e.h < best_h) {
      if (best_h >= 0) priority[1] -= options.preferred_boost;
      best_h = e.h;
    }
    successors.applicable_actions(s, applicable);
    for (ActionId a : applicable) {
      if (!forbidden.empty() && forbidden.contains(s, a)) continue;
      open[0].push(OpenEntry{e.h, sequence++, id, a});
      if (options.use_helpful_actions && std::binary_search(e.helpful_actions.begin(), e.helpful_actions.end(), a))
        open[1].push(OpenEntry{e.h, sequence++, id, a});
    }
    return true;
  };

  try {
    auto [root, fresh_root] = register_node(start, -1, -1);
    (void)fresh_root;
    if (is_goal(task, start)) {
      result.end_state = start;
      return finish(SearchStatus::Solved);
    }
    if (!expand(start, root)) return finish(SearchStatus::Unsolvable);
    while (!open[0].empty() || !open[1].empty()) {
      options.deadline.check();
      int q;
      if (open[1].empty())
        q = 0;
      else if (open[0].empty())
        q = 1;
      else
        q = priority[1] <= priority[0] ? 1 : 0;
      ++priority[q];
      OpenEntry entry = open[q].top();
      open[q].pop();
      State parent = registry.get(entry.parent);
      State child = apply(task, parent, entry.action);
      ++stats.generated;
      if (registry.find(child) >= 0) continue;
      if (options.validator) {
        TransitionCheck check = options.validator->check(parent, entry.action, child);
        if (!check.accepted) {
          ++stats.rejected_transitions;
          State updated = parent;
          add_facts(task, updated, check.facts_to_add);
          if (updated == parent) {
            forbidden.add(parent, entry.action);
            continue;
          }
          auto [uid, fresh] = registry.insert(updated);
          if (fresh) {
            nodes.push_back(nodes[entry.parent]);
            expand(updated, uid);
          }
          continue;
        }
      }
      auto [id, fresh] = register_node(child, entry.parent, entry.action);
      (void)fresh;
      if (is_goal(task, child)) {
        extract_plan(id);
        result.end_state = child;
        return finish(SearchStatus::Solved);
      }
      if (registry.size() > options.max_states) return finish(SearchStatus::Failed);
      expand(child, id);
    }
  } catch (const TimeoutError&) {
    return finish(SearchStatus::Timeout);
  }
  return finish(SearchStatus::Unsolvable);
}

}  // namespace htamp::task
