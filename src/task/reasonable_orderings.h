// Reasonable orderings of landmarks before goals (Koehler and Hoffmann 2000; Hoffmann, Porteous and
// Sebastia 2004): a landmark A must be reached before goal g is achieved for good, because achieving
// g first would have to be undone to reach A. In the blocks world: to build a tower on C while C
// still stands on U, and U is needed elsewhere, first clear U — (clear U) needs (clear C), which a
// block on C destroys.
//
// Computed from the current state, so a planner can ask again after every step: the answer changes
// as blocks move. A goal agenda is static and cannot see this; this is what completes it.
#pragma once

#include <vector>

#include "task/deadline.h"
#include "task/mutexes.h"
#include "task/relaxed_exploration.h"
#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

// The non-goal landmarks (false in `s`, needed by every plan from `s` to the task's goal) that are
// reasonably ordered before one of `goals`: A is ordered before g if g interferes with A — they are
// mutex, or g is mutex with a fact every first achiever of A needs, or every first achiever of A
// deletes g — unless A cannot be reached before g at all. Landmarks mutex with a fact of `keep` are
// left out (they cannot be reached while `keep` holds). Ordered so that a landmark comes before
// those that are relaxed-unreachable without it; ties by fact id.
std::vector<FactId> landmarks_to_reach_before(const Task& task, const MutexTable& mutexes, RelaxedExploration& ex,
                                              const State& s, const std::vector<FactId>& goals,
                                              const std::vector<FactId>& keep, const Deadline& deadline);

}  // namespace htamp::task
