#include "task/enforced_hill_climbing.h"

#include <algorithm>
#include <optional>
#include <unordered_map>

#include "task/search_run.h"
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

// One run of enforced hill-climbing (see enforced_hill_climbing.h): from the current state, a
// breadth-first search for a state with a smaller h, then its path committed (through the validator,
// which may refuse a transition and teach its state facts), until the goal holds.
class EnforcedHillClimbing : SearchRun {
 public:
  EnforcedHillClimbing(const Task& task, Heuristic& heuristic, const State& start, const EhcOptions& options)
      : SearchRun(task, heuristic, start, options.goal.empty() ? task.goal : options.goal),
        options_(options),
        visited_(task.num_facts()) {}

  SearchResult run() {
    current_ = start_;
    current_eval_ = evaluate_and_learn(task_, heuristic_, current_, goal_, stats());
    if (current_eval_.dead_end) return clock_.finish(result_, SearchStatus::Unsolvable);
    return clock_.run(result_, [this] { return climb(); });
  }

 private:
  SearchStatus climb();
  // Breadth-first from the current state to one with a smaller h: the node found (its state and
  // evaluation in found_), else -1; a status when a budget ends the search.
  int improve(std::optional<SearchStatus>& end);
  // The successors of node `head` into the breadth-first layer; the new node with a smaller h, or -1.
  int expand(size_t head);
  // Commits the path to node `found`; false when the validator refused a transition (the current state
  // then has the facts it taught), with `end` set if that state is a dead end.
  bool commit(int found, std::optional<SearchStatus>& end);
  // Facts a refused transition taught about a state: re-applied whenever the search meets that state
  // again, so that a refusal cannot send EHC round in a cycle.
  void recall(State& s) const {
    if (taught_.empty()) return;
    auto it = taught_.find(s);
    if (it != taught_.end()) add_facts(task_, s, it->second);
  }

  const EhcOptions& options_;
  std::unordered_map<State, std::vector<FactId>, StateHash> taught_;
  StateRegistry visited_;
  std::vector<BfsNode> nodes_;
  std::vector<ActionId> applicable_;
  State current_;
  Evaluation current_eval_;
  State found_state_;
  Evaluation found_eval_;
};

SearchStatus EnforcedHillClimbing::climb() {
  while (!current_.contains_all(goal_)) {
    std::optional<SearchStatus> end;
    const int found = improve(end);
    if (end) return *end;
    if (found < 0) return SearchStatus::Failed;
    if (!commit(found, end)) {
      if (end) return *end;
      continue;
    }
    current_ = std::move(found_state_);
    current_eval_ = std::move(found_eval_);
  }
  result_.end_state = current_;
  return SearchStatus::Solved;
}

int EnforcedHillClimbing::improve(std::optional<SearchStatus>& end) {
  visited_.clear();
  nodes_.clear();
  visited_.insert(current_);
  nodes_.push_back(BfsNode{-1, -1, current_, current_eval_.helpful_actions});
  const long evaluated_at_start = stats().evaluated;
  for (size_t head = 0; head < nodes_.size(); ++head) {
    options_.deadline.check();
    if ((options_.max_evaluations > 0 && stats().evaluated > options_.max_evaluations) ||
        (options_.max_plateau_evaluations > 0 &&
         stats().evaluated - evaluated_at_start > options_.max_plateau_evaluations)) {
      end = SearchStatus::Failed;
      return -1;
    }
    const int found = expand(head);
    if (found >= 0) return found;
    if (static_cast<long>(nodes_.size()) > options_.max_states_per_iteration) break;
  }
  return -1;
}

int EnforcedHillClimbing::expand(size_t head) {
  const State s = nodes_[head].state;
  ++stats().expanded;
  if (options_.helpful_actions_only) {
    applicable_ = std::move(nodes_[head].helpful);
  } else {
    successors_.applicable_actions(s, applicable_);
  }
  nodes_[head].helpful.clear();
  for (ActionId a : applicable_) {
    if (!forbidden_.empty() && forbidden_.contains(s, a)) continue;
    State t = apply(task_, s, a);
    ++stats().generated;
    recall(t);
    if (!visited_.insert(t).second) continue;
    const int id = static_cast<int>(nodes_.size());
    Evaluation e = evaluate_and_learn(task_, heuristic_, t, goal_, stats());
    if (e.dead_end) continue;
    if (options_.added_goal_deletion && deletes_added_goal(task_, goal_, s, t, e.relaxed_plan)) continue;
    if (!e.learned_facts.empty()) visited_.insert(t);
    nodes_.push_back(BfsNode{static_cast<int>(head), a, t, {}});
    if (e.h < current_eval_.h) {
      found_state_ = std::move(t);
      found_eval_ = std::move(e);
      return id;
    }
    nodes_[id].helpful = std::move(e.helpful_actions);
    if (static_cast<long>(nodes_.size()) > options_.max_states_per_iteration) break;
  }
  return -1;
}

bool EnforcedHillClimbing::commit(int found, std::optional<SearchStatus>& end) {
  std::vector<ActionId> path;
  for (int n = found; nodes_[n].parent >= 0; n = nodes_[n].parent) path.push_back(nodes_[n].action);
  std::reverse(path.begin(), path.end());
  if (!options_.validator) {
    result_.plan.insert(result_.plan.end(), path.begin(), path.end());
    return true;
  }
  State s = current_;
  for (ActionId a : path) {
    State t = apply(task_, s, a);
    TransitionCheck check = options_.validator->check(s, a, t);
    if (!check.accepted) {
      ++stats().rejected_transitions;
      State updated = s;
      add_facts(task_, updated, check.facts_to_add);
      if (updated == s)
        forbidden_.add(s, a);
      else
        taught_[s] = check.facts_to_add;
      current_ = updated;
      current_eval_ = evaluate_and_learn(task_, heuristic_, current_, goal_, stats());
      if (current_eval_.dead_end) end = SearchStatus::Failed;
      return false;
    }
    result_.plan.push_back(a);
    s = std::move(t);
  }
  return true;
}

}  // namespace

SearchResult enforced_hill_climbing(const Task& task, Heuristic& heuristic, const State& start, const EhcOptions& options) {
  return EnforcedHillClimbing(task, heuristic, start, options).run();
}

}  // namespace htamp::task
