// What every run of a search engine holds (enforced hill-climbing, best-first): the task, its heuristic,
// the start, the goal it aims at, the result being built with its clock, the successor generator and the
// transitions refused for good. A base for the engines' classes, as Fast Downward's SearchEngine is.
#pragma once

#include <vector>

#include "task/heuristic.h"
#include "task/search.h"
#include "task/successor.h"

namespace htamp::task {

class SearchRun {
 protected:
  // All must outlive the run.
  SearchRun(const Task& task, Heuristic& heuristic, const State& start, const std::vector<FactId>& goal)
      : task_(task), heuristic_(heuristic), start_(start), goal_(goal), successors_(task) {}

  SearchStatistics& stats() { return result_.statistics; }

  SearchClock clock_;
  SearchResult result_;
  const Task& task_;
  Heuristic& heuristic_;
  const State& start_;
  const std::vector<FactId>& goal_;
  SuccessorGenerator successors_;
  ForbiddenTransitions forbidden_;
};

}  // namespace htamp::task
