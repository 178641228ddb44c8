#include "task/best_first_search.h"

#include <algorithm>
#include <memory>
#include <queue>

#include "task/h2_pruning.h"
#include "task/landmarks.h"
#include "task/novelty.h"
#include "task/pattern_dead_ends.h"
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
  SearchClock clock;
  SearchResult result;
  SearchStatistics& stats = result.statistics;
  auto finish = [&](SearchStatus status) { return clock.finish(result, status); };

  const std::vector<FactId>& goal = options.goal.empty() ? task.goal : options.goal;
  const SearchStatus exhausted = options.goal.empty() ? SearchStatus::Unsolvable : SearchStatus::Failed;
  SuccessorGenerator successors(task);
  ForbiddenTransitions forbidden;
  StateRegistry registry(task.num_facts());
  std::vector<Node> nodes;
  // 0: all successors by h_FF, 1: successors by helpful actions by h_FF, 2 and 3: the same by the
  // landmark count.
  // 4: all successors by the parent's novelty among the states with its h_FF, then by that h.
  OpenList open[5];
  long priority[5] = {0, 0, 0, 0, 0};
  std::unique_ptr<NoveltyTable> novelty;
  if (options.use_novelty) novelty = std::make_unique<NoveltyTable>(task.num_facts());
  long sequence = 0;
  int best_h = -1, best_lm = -1;
  std::vector<ActionId> applicable;

  std::unique_ptr<LandmarkGraph> landmarks;  // built inside the try below: it checks the deadline
  std::vector<LandmarkGraph::Reached> reached;  // per node, when landmarks are used

  // h^2 dead-end checks (see BestFirstOptions::h2_dead_ends).
  std::unique_ptr<ProbedH2DeadEnds> h2;
  auto h2_dead_end = [&](const State& s) { return h2 && h2->dead_end(s, goal, options.deadline); };

  auto register_node = [&](const State& s, int parent, ActionId action) {
    auto [id, fresh] = registry.insert(s);
    if (fresh) {
      nodes.push_back(Node{parent, action});
      if (landmarks) reached.push_back(parent < 0 ? landmarks->initial_reached(s) : landmarks->progress(reached[parent], s));
    }
    return std::make_pair(id, fresh);
  };
  auto copy_node = [&](int from) {
    nodes.push_back(nodes[from]);
    if (landmarks) reached.push_back(reached[from]);
  };
  auto extract_plan = [&](int id) {
    for (int n = id; nodes[n].parent >= 0; n = nodes[n].parent) result.plan.push_back(nodes[n].action);
    std::reverse(result.plan.begin(), result.plan.end());
  };
  // Evaluates the node's state and puts its successors into the open lists; false on a dead end.
  auto expand = [&](State s, int id) {
    if (options.pattern_dead_ends && options.pattern_dead_ends->dead_end(s)) return false;
    Evaluation e = evaluate_and_learn(task, heuristic, s, goal, stats);
    if (e.dead_end || h2_dead_end(s)) return false;
    if (!e.learned_facts.empty()) {
      auto [updated, fresh] = registry.insert(s);
      if (fresh) copy_node(id);  // same path, more knowledge
      id = updated;
    }
    ++stats.expanded;
    int lm = landmarks ? landmarks->count(reached[id], s) : 0;
    bool progress = false;
    if (best_h < 0 || e.h < best_h) {
      progress = best_h >= 0;
      best_h = e.h;
    }
    if (landmarks && (best_lm < 0 || lm < best_lm)) {
      progress = progress || best_lm >= 0;
      best_lm = lm;
    }
    if (progress) {
      priority[1] -= options.preferred_boost;
      priority[3] -= options.preferred_boost;
    }
    // Novelty first, h_FF among equal novelty (h fits below 2^24 in the key).
    const int novelty_key = novelty ? novelty->record(s, e.h) * (1 << 24) + std::min(e.h, (1 << 24) - 1) : 0;
    successors.applicable_actions(s, applicable);
    for (ActionId a : applicable) {
      if (!forbidden.empty() && forbidden.contains(s, a)) continue;
      bool helpful = options.use_helpful_actions &&
                     std::binary_search(e.helpful_actions.begin(), e.helpful_actions.end(), a);
      open[0].push(OpenEntry{e.h, sequence++, id, a});
      if (helpful) open[1].push(OpenEntry{e.h, sequence++, id, a});
      if (novelty) open[4].push(OpenEntry{novelty_key, sequence++, id, a});
      if (landmarks) {
        open[2].push(OpenEntry{lm, sequence++, id, a});
        if (helpful) open[3].push(OpenEntry{lm, sequence++, id, a});
      }
    }
    return true;
  };

  try {
    if (options.h2_dead_ends) h2 = std::make_unique<ProbedH2DeadEnds>(task, options.h2_max_facts, options.h2_probe);
    if (options.use_landmarks && options.goal.empty()) {
      landmarks = std::make_unique<LandmarkGraph>(task, start, options.deadline, options.goal_agenda);
      if (landmarks->size() == 0) landmarks.reset();
    }
    auto [root, fresh_root] = register_node(start, -1, -1);
    (void)fresh_root;
    if (start.contains_all(goal)) {
      result.end_state = start;
      return finish(SearchStatus::Solved);
    }
    if (!expand(start, root)) return finish(exhausted);
    while (true) {
      options.deadline.check();
      // The non-empty open list with the lowest priority counter; preferred lists win ties.
      int q = -1;
      for (int k : {1, 3, 0, 2, 4})
        if (!open[k].empty() && (q < 0 || priority[k] < priority[q])) q = k;
      if (q < 0) break;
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
            copy_node(entry.parent);
            expand(updated, uid);
          }
          continue;
        }
      }
      auto [id, fresh] = register_node(child, entry.parent, entry.action);
      (void)fresh;
      if (child.contains_all(goal)) {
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
  return finish(exhausted);
}

}  // namespace htamp::task
