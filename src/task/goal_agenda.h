// FF's goal agenda (Koehler & Hoffmann 2000): the goals split into entries that are achieved one
// after the other, so that enforced hill-climbing does not achieve a goal it must destroy later
// (the tower-building problem of the blocks world).
//
// Ordering "A before B" is approximated this way: take a state where B was just achieved — the start
// state with FF's relaxed plan for B pseudo-executed (deletes and adds applied in plan order), or if
// B is a relaxed dead end, the start state plus B minus the facts every achiever of B deletes; if A is
// then unreachable in the delete relaxation without an action that deletes B, B would have to be
// destroyed to achieve A, so A comes first. (Pseudo-executing the relaxed plan removes start facts
// that achieving B destroys, e.g. the block that had to be taken off B's support, which the plain
// "start plus B" set would keep, inconsistent with B.) Entries are the strongly connected components of these
// orderings, grouped by their depth in the ordering graph.
#pragma once

#include <vector>

#include "task/deadline.h"
#include "task/heuristic.h"
#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

// Entries in order; every goal fact is in exactly one entry. A single entry when no ordering was found
// (or the goal is too large for the quadratic test).
// `heuristic` must support other goals (it guides the short searches).
std::vector<std::vector<FactId>> compute_goal_agenda(const Task& task, const State& start, Heuristic& heuristic,
                                                     const Deadline& deadline);

}  // namespace htamp::task
