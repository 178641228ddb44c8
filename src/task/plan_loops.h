// Loops in a plan: a stretch of actions that leads back to a state the plan was in before it changes
// nothing (a search that walked up to a choice and turned back leaves them). Cut out, the plan reaches
// the same goal through a subset of its own states.
#pragma once

#include <vector>

#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

// `plan` (applicable from `start`) with every loop removed: from each state on, the actions up to its
// last visit are dropped. The states the result passes through are states of `plan`, in order.
std::vector<ActionId> without_loops(const Task& task, const State& start, const std::vector<ActionId>& plan);

}  // namespace htamp::task
