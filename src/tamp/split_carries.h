// Carries split by a wait. After a carry is refused because something still stands in its way, hill-
// climbing sometimes carries the object to an intermediate slot, holds it there while the other arm
// clears the way, and carries it on: two MoveHolding actions where one would do. Merged, the arm holds
// the object where it picked it while the other arm works, then carries it straight to the second
// carry's destination: one action fewer. The merged plan must still be realized by motion planning
// (the caller validates it and keeps the original where it fails).
#pragma once

#include <vector>

#include "tamp/task_geometry.h"
#include "task/state.h"

namespace htamp::tamp {

// `plan` with each pair of MoveHolding actions of one arm and object that no action of that arm
// separates replaced by the task's single MoveHolding from the first's origin to the second's
// destination, made where the second was; the result is applicable from `start`. Unchanged where the
// task has no such action or the merged plan would not apply.
std::vector<task::ActionId> merge_split_carries(const TaskGeometry& geometry, const task::State& start,
                                                const std::vector<task::ActionId>& plan);

}  // namespace htamp::tamp
