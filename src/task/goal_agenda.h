// FF's goal agenda (Koehler & Hoffmann 2000): the goals split into entries that are achieved one
// after the other, so that enforced hill-climbing does not achieve a goal it must destroy later
// (the tower-building problem of the blocks world).
//
// "A before B" (a heuristic reasonable ordering) is detected as FF does, without looking at any
// state: once B is achieved, the facts every achiever of B deletes (B's false set) are false;
// disable the operators that delete B or need a fact of that false set; if then no achiever of A
// has every precondition achievable by some enabled operator, A cannot be achieved without
// destroying B, so A comes first. The orderings are closed transitively, each goal gets the degree
// (orderings into it minus orderings out of it), and the entries are the goals grouped by increasing
// degree, the goals without any ordering last.
#pragma once

#include <vector>

#include "task/task.h"

namespace htamp::task {

// Entries in order; every goal fact is in exactly one entry. A single entry when no ordering was
// found (or the goal is too large for the quadratic test).
std::vector<std::vector<FactId>> compute_goal_agenda(const Task& task);

}  // namespace htamp::task
