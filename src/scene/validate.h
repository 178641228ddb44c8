// Consistency checks of a whole problem; the loader runs them, generators' outputs must pass them.
#pragma once

#include "scene/problem.h"

namespace htamp::scene {

// Smallest interpenetration reported as an overlap (touching is allowed).
constexpr double kOverlapTolerance = 1e-6;  // m

// Throws htamp::InputError (at the offending declaration's file:line) for: bad or duplicate names, unknown
// supports, non-positive sizes or masses, objects not upright, floating objects, objects off the table,
// interpenetrating objects (movable/movable, movable/fixed, fixed/fixed), regions off their support,
// region capacity or no-stacking violated at the start, the stacking rule violated at the start, goal
// literals naming unknown objects, regions or arms, and a malformed robot start.
void validate_problem(const Problem& problem);

}  // namespace htamp::scene
