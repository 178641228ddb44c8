#include "task/ff_planner.h"

#include <algorithm>
#include <memory>
#include <optional>

#include "task/goal_agenda.h"
#include "task/mutexes.h"
#include "task/reasonable_orderings.h"
#include "task/relaxed_exploration.h"

namespace htamp::task {

namespace {

// What asks, before each agenda entry, which landmarks must be reached first (reasonable_orderings.h).
struct OrderingOracle {
  MutexTable mutexes;
  RelaxedExploration exploration;
  OrderingOracle(const Task& task, const State& start, const Deadline& deadline)
      : mutexes(task, start, deadline), exploration(task) {}
};

std::vector<FactId> sorted_union(std::vector<FactId> a, const std::vector<FactId>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
  return a;
}

// Enforced hill-climbing entry by entry along `agenda`, each entry's goals kept for the entries after
// it. With an oracle, each entry is preceded by climbs to the landmarks reasonably ordered before its
// goals, one at a time, asked again after each (at most `max_detours` per entry).
SearchResult climb_agenda(const Task& task, Heuristic& heuristic, const State& start,
                          const std::vector<std::vector<FactId>>& agenda, const PlannerOptions& options,
                          OrderingOracle* oracle, int max_detours = 64) {
  SearchResult out;
  State current = start;
  std::vector<FactId> kept;
  auto climb = [&](const std::vector<FactId>& goal) {
    EhcOptions ehc;
    ehc.deadline = options.deadline;
    ehc.validator = options.validator;
    ehc.max_plateau_evaluations = options.max_plateau_evaluations;
    ehc.goal = goal;
    SearchResult r = enforced_hill_climbing(task, heuristic, current, ehc);
    out.statistics += r.statistics;
    if (r.status == SearchStatus::Solved) {
      out.plan.insert(out.plan.end(), r.plan.begin(), r.plan.end());
      current = std::move(r.end_state);
    }
    return r.status;
  };
  for (size_t i = 0; i < agenda.size(); ++i) {
    // Landmarks reached by detours stay required until the entry is achieved: C taken off U so that
    // a tower can be built on C must not go back onto U on the way.
    std::vector<FactId> detours;
    if (oracle) {
      for (int detour = 0; detour < max_detours; ++detour) {
        std::vector<FactId> first = landmarks_to_reach_before(task, oracle->mutexes, oracle->exploration, current,
                                                              agenda[i], sorted_union(kept, detours), options.deadline);
        if (first.empty()) break;
        std::vector<FactId> with = sorted_union(detours, {first.front()});
        SearchStatus st = climb(sorted_union(kept, with));
        if (st == SearchStatus::Timeout) return out.status = st, out;
        if (st != SearchStatus::Solved) break;  // try the entry itself
        detours = std::move(with);
      }
    }
    kept = sorted_union(kept, agenda[i]);
    // The last entry aims at the task's goal itself (empty goal), which includes every entry.
    // (A detour landmark mutex with a goal of the entry was ordered before that goal: let it go.)
    std::vector<FactId> still;
    for (FactId d : detours)
      if (std::none_of(agenda[i].begin(), agenda[i].end(), [&](FactId g) { return oracle->mutexes.mutex(d, g); }))
        still.push_back(d);
    SearchStatus st = climb(i + 1 < agenda.size() || !still.empty() ? sorted_union(kept, still) : std::vector<FactId>{});
    // From the start state, a relaxed dead end towards part of the goal proves the task unsolvable;
    // from a later state it only says EHC walked into a dead end.
    if (st == SearchStatus::Unsolvable && (i > 0 || oracle)) st = SearchStatus::Failed;
    if (st != SearchStatus::Solved) return out.status = st, out;
  }
  out.status = SearchStatus::Solved;
  out.end_state = std::move(current);
  return out;
}

// Computes the projections into `kept` (unless the task has dynamic facts; kept only where they find
// dead ends). Returns the status to stop with when they prove the task unsolvable or time runs out.
std::optional<SearchStatus> compute_pattern_dead_ends(const Task& task, const State& start, const PlannerOptions& options,
                                                      const PatternDeadEndOptions& patterns, PlannerResult& out,
                                                      std::unique_ptr<PatternDeadEnds>& kept) {
  kept.reset();
  try {
    kept = std::make_unique<PatternDeadEnds>(task, start, options.deadline, patterns);
  } catch (const TimeoutError&) {
    return SearchStatus::Timeout;
  }
  out.patterns = kept->statistics();
  ++out.pattern_rounds;
  if (kept->start_dead()) return SearchStatus::Unsolvable;
  if (!kept->active()) kept.reset();
  return std::nullopt;
}

}  // namespace

PlannerResult plan_with_ff_strategy(const Task& task, Heuristic& heuristic, const State& start, const PlannerOptions& options) {
  PlannerResult out;
  SearchStatistics total;
  std::unique_ptr<PatternDeadEnds> dead_ends;
  const bool patterns = options.pattern_dead_ends &&
                        std::none_of(task.facts.begin(), task.facts.end(), [](const Fact& f) { return f.dynamic; });
  // Proven unsolvable by the projections, or out of time while computing them.
  auto stop_with = [&](SearchStatus status) {
    out.result = SearchResult{};
    out.result.status = status;
    out.result.statistics = total;
    return out;
  };
  if (options.mode != SearchMode::BestFirst) {
    const bool agenda_possible = options.goal_agenda && heuristic.supports_other_goals();
    std::vector<std::vector<FactId>> agenda{task.goal};
    if (agenda_possible) agenda = compute_goal_agenda(task);
    SearchResult r = climb_agenda(task, heuristic, start, agenda, options, nullptr);
    total += r.statistics;
    // Second try: the same agenda, with detours to the landmarks that must come before each entry.
    if (r.status == SearchStatus::Failed && agenda_possible && options.reasonable_orderings) {
      out.used_reasonable_orderings = true;
      try {
        OrderingOracle oracle(task, start, options.deadline);
        r = climb_agenda(task, heuristic, start, agenda, options, &oracle);
      } catch (const TimeoutError&) {
        r.status = SearchStatus::Timeout;
      }
      total += r.statistics;
    }
    if (r.status != SearchStatus::Failed || options.mode == SearchMode::EnforcedHillClimbingOnly) {
      out.result = std::move(r);
      out.result.statistics = total;
      return out;
    }
    out.used_fallback = true;
  }
  // The projections only for best-first search: where the climbs succeed (blocks' second climb),
  // they would cost more than they help.
  if (patterns)
    if (auto stop = compute_pattern_dead_ends(task, start, options, options.first_patterns, out, dead_ends))
      return stop_with(*stop);
  BestFirstOptions bfs;
  if (uses_key(options.best_first_lists, OpenListKey::LandmarkCount) && options.goal_agenda && heuristic.supports_other_goals())
    bfs.goal_agenda = compute_goal_agenda(task);
  bfs.deadline = options.deadline;
  bfs.validator = options.validator;
  auto best_first = [&](long max_states) {
    bfs.pattern_dead_ends = dead_ends.get();
    // Not where the projections found dead ends: the landmark count rewards reaching landmarks early,
    // which leads into them (elevator 124: 1 000 expansions without it, 770 000 with it and unsolved).
    bfs.open_lists.clear();
    for (const OpenListSpec& l : options.best_first_lists)
      if (!(dead_ends && l.key == OpenListKey::LandmarkCount)) bfs.open_lists.push_back(l);
    bfs.max_states = max_states;
    out.result = greedy_best_first_search(task, heuristic, start, bfs);
    total += out.result.statistics;
    out.result.statistics = total;
  };
  // A second round only where the first found dead ends or ran out of budget: otherwise no pair of
  // goal objects has dead abstract states, and no larger pattern is tried.
  if (!patterns || (!dead_ends && !out.patterns.budget_exhausted)) {
    best_first(bfs.max_states);
    return out;
  }
  const long max_states = bfs.max_states;
  best_first(std::min(options.first_round_states, max_states));
  if (out.result.status != SearchStatus::Failed || options.first_round_states >= max_states) return out;
  // Second round: larger projections, best-first search again.
  if (auto stop = compute_pattern_dead_ends(task, start, options, options.patterns, out, dead_ends)) return stop_with(*stop);
  best_first(max_states);
  return out;
}

SearchResult climb_goal_agenda(const Task& task, Heuristic& heuristic, const State& start,
                               const std::vector<std::vector<FactId>>& agenda, const PlannerOptions& options) {
  return climb_agenda(task, heuristic, start, agenda, options, nullptr);
}

}  // namespace htamp::task
