#include "task/ff_planner.h"

namespace htamp::task {

PlannerResult plan_with_ff_strategy(const Task& task, Heuristic& heuristic, const State& start, const PlannerOptions& options) {
  PlannerResult out;
  SearchStatistics total;
  if (options.mode == SearchMode::EnforcedHillClimbing) {
    EhcOptions ehc;
    ehc.deadline = options.deadline;
    ehc.validator = options.validator;
    SearchResult r = enforced_hill_climbing(task, heuristic, start, ehc);
    total += r.statistics;
    if (r.status != SearchStatus::Failed) {
      out.result = std::move(r);
      return out;
    }
    out.used_fallback = true;
  }
  BestFirstOptions bfs;
  bfs.deadline = options.deadline;
  bfs.validator = options.validator;
  out.result = greedy_best_first_search(task, heuristic, start, bfs);
  total += out.result.statistics;
  out.result.statistics = total;
  return out;
}

}  // namespace htamp::task
