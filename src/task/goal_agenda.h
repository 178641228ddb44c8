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

// Goals by what they need: first every goal no other goal's achievers all require, then the goals whose
// every achiever requires a goal of an earlier entry (a box stacked on another needs the other in its
// place), and so on. Climbing the entries in turn, nothing is carried towards a goal before the goals it
// needs hold (HTAMP's tray: B is not handed over early and parked while A is still to come).
std::vector<std::vector<FactId>> compute_goal_layers(const Task& task);

}  // namespace htamp::task
