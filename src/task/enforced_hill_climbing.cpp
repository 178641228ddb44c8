#include "task/enforced_hill_climbing.h"

#include <algorithm>
#include <unordered_map>

#include "task/state_registry.h"
#include "task/successor.h"

namespace htamp::task {

namespace {

struct BfsNode {
  int parent;
  ActionId action;
  State state;  // with the facts its evaluation learned
  std::vector<ActionId> helpful;
};

// True if a goal fact that became true from `s` to `t` is deleted by an action of t's relaxed plan.
bool deletes_added_goal(const Task& task, const std::vector<FactId>& goal, const State& s, const State& t,
                        const RelaxedPlan& plan) {
  thread_local std::vector<FactId> added;
  added.clear();
  for (FactId g : goal)
    if (t.test(g) && !s.test(g)) added.push_back(g);
  if (added.empty()) return false;
  auto falsifies = [&](const std::vector<FactId>& add, const std::vector<FactId>& del) {
    for (FactId g : added)
      if (effect_falsifies(task, add, del, g)) return true;
    return false;
  };
  for (const auto& layer : plan.layers)
    for (ActionId a : layer) {
      const GroundAction& action = task.actions[a];
      if (falsifies(action.add, action.del)) return true;
      for (const ConditionalEffect& c : action.conditional)
        if (falsifies(c.add, c.del)) return true;
    }
  return false;
}

}  // namespace

SearchResult enforced_hill_climbing(const Task& task, Heuristic& heuristic, const State& start, const EhcOptions& options) {
  SearchClock clock;
  SearchResult result;
  SearchStatistics& stats = result.statistics;
  auto finish = [&](SearchStatus status) { return clock.finish(result, status); };

  SuccessorGenerator successors(task);
  ForbiddenTransitions forbidden;
  // Facts a refused transition taught about a state: re-applied whenever the search meets that state
  // again, so that a refusal cannot send EHC round in a cycle.
  std::unordered_map<State, std::vector<FactId>, StateHash> taught;
  auto recall = [&](State& s) {
    if (taught.empty()) return;
    auto it = taught.find(s);
    if (it != taught.end()) add_facts(task, s, it->second);
  };
  StateRegistry visited(task.num_facts());
  std::vector<BfsNode> nodes;
  std::vector<ActionId> applicable;

  const std::vector<FactId>& goal = options.goal.empty() ? task.goal : options.goal;
  State current = start;
  Evaluation current_eval = evaluate_and_learn(task, heuristic, current, goal, stats);
  if (current_eval.dead_end) return finish(SearchStatus::Unsolvable);

  try {
    while (!current.contains_all(goal)) {
      // Breadth-first search for a state with a smaller h than the current one.
      visited.clear();
      nodes.clear();
      visited.insert(current);
      nodes.push_back(BfsNode{-1, -1, current, current_eval.helpful_actions});
      int found = -1;
      long evaluated_at_start = stats.evaluated;
      State found_state;
      Evaluation found_eval;
      for (size_t head = 0; head < nodes.size() && found < 0; ++head) {
        options.deadline.check();
        if (options.max_evaluations > 0 && stats.evaluated > options.max_evaluations) return finish(SearchStatus::Failed);
        if (options.max_plateau_evaluations > 0 && stats.evaluated - evaluated_at_start > options.max_plateau_evaluations)
          return finish(SearchStatus::Failed);
        State s = nodes[head].state;
        ++stats.expanded;
        if (options.helpful_actions_only) {
          applicable = std::move(nodes[head].helpful);
        } else {
          successors.applicable_actions(s, applicable);
        }
        nodes[head].helpful.clear();
        for (ActionId a : applicable) {
          if (!forbidden.empty() && forbidden.contains(s, a)) continue;
          State t = apply(task, s, a);
          ++stats.generated;
          recall(t);
          if (!visited.insert(t).second) continue;
          int id = static_cast<int>(nodes.size());
          Evaluation e = evaluate_and_learn(task, heuristic, t, goal, stats);
          if (e.dead_end) continue;
          if (options.added_goal_deletion && deletes_added_goal(task, goal, s, t, e.relaxed_plan)) continue;
          if (!e.learned_facts.empty()) visited.insert(t);
          nodes.push_back(BfsNode{static_cast<int>(head), a, t, {}});
          if (e.h < current_eval.h) {
            found = id;
            found_state = std::move(t);
            found_eval = std::move(e);
            break;
          }
          nodes[id].helpful = std::move(e.helpful_actions);
          if (static_cast<long>(nodes.size()) > options.max_states_per_iteration) break;
        }
        if (static_cast<long>(nodes.size()) > options.max_states_per_iteration) break;
      }
      if (found < 0) return finish(SearchStatus::Failed);

      std::vector<ActionId> path;
      for (int n = found; nodes[n].parent >= 0; n = nodes[n].parent) path.push_back(nodes[n].action);
      std::reverse(path.begin(), path.end());

      // Commit the path, transition by transition, unless execution refuses one.
      bool refused = false;
      if (options.validator) {
        State s = current;
        for (ActionId a : path) {
          State t = apply(task, s, a);
          TransitionCheck check = options.validator->check(s, a, t);
          if (!check.accepted) {
            ++stats.rejected_transitions;
            State updated = s;
            add_facts(task, updated, check.facts_to_add);
            if (updated == s)
              forbidden.add(s, a);
            else
              taught[s] = check.facts_to_add;
            current = updated;
            current_eval = evaluate_and_learn(task, heuristic, current, goal, stats);
            if (current_eval.dead_end) return finish(SearchStatus::Failed);
            refused = true;
            break;
          }
          result.plan.push_back(a);
          s = std::move(t);
        }
      } else {
        result.plan.insert(result.plan.end(), path.begin(), path.end());
      }
      if (refused) continue;
      current = std::move(found_state);
      current_eval = std::move(found_eval);
    }
  } catch (const TimeoutError&) {
    return finish(SearchStatus::Timeout);
  }
  result.end_state = current;
  return finish(SearchStatus::Solved);
}

}  // namespace htamp::task
