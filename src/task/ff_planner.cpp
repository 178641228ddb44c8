#include "task/ff_planner.h"

#include <algorithm>

#include "task/goal_agenda.h"

namespace htamp::task {

PlannerResult plan_with_ff_strategy(const Task& task, Heuristic& heuristic, const State& start, const PlannerOptions& options) {
  PlannerResult out;
  SearchStatistics total;
  if (options.mode == SearchMode::EnforcedHillClimbing) {
    std::vector<std::vector<FactId>> agenda{task.goal};
    if (options.goal_agenda && heuristic.supports_other_goals()) agenda = compute_goal_agenda(task);
    State current = start;
    std::vector<ActionId> plan;
    std::vector<FactId> goal_so_far;
    bool failed = false;
    for (size_t i = 0; i < agenda.size() && !failed; ++i) {
      EhcOptions ehc;
      ehc.deadline = options.deadline;
      ehc.validator = options.validator;
      ehc.max_plateau_evaluations = options.max_plateau_evaluations;
      goal_so_far.insert(goal_so_far.end(), agenda[i].begin(), agenda[i].end());
      std::sort(goal_so_far.begin(), goal_so_far.end());
      if (i + 1 < agenda.size()) ehc.goal = goal_so_far;  // the last entry aims at the task's goal itself
      SearchResult r = enforced_hill_climbing(task, heuristic, current, ehc);
      total += r.statistics;
      // From the start state, a relaxed dead end towards part of the goal proves the task unsolvable;
      // from a later state it only says EHC walked into a dead end.
      if (r.status == SearchStatus::Timeout || (r.status == SearchStatus::Unsolvable && i == 0)) {
        out.result = std::move(r);
        out.result.statistics = total;
        return out;
      }
      if (r.status != SearchStatus::Solved) {
        failed = true;
        break;
      }
      plan.insert(plan.end(), r.plan.begin(), r.plan.end());
      current = std::move(r.end_state);
    }
    if (!failed) {
      out.result.status = SearchStatus::Solved;
      out.result.plan = std::move(plan);
      out.result.end_state = std::move(current);
      out.result.statistics = total;
      return out;
    }
    out.used_fallback = true;
  }
  BestFirstOptions bfs;
  bfs.use_landmarks = options.landmarks_in_best_first;
  if (bfs.use_landmarks && options.goal_agenda && heuristic.supports_other_goals()) bfs.goal_agenda = compute_goal_agenda(task);
  bfs.deadline = options.deadline;
  bfs.validator = options.validator;
  out.result = greedy_best_first_search(task, heuristic, start, bfs);
  total += out.result.statistics;
  out.result.statistics = total;
  return out;
}

}  // namespace htamp::task
