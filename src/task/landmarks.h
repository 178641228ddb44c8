// Fact landmarks and the landmark-count heuristic (Richter, Helmert and Westphal 2008, as in LAMA):
// the best-first fall-back alternates it with h_FF, which helps most where h_FF has large plateaus
// (the blocks world with towers to take apart).
//
// A fact is a landmark if every plan makes it true at some point: found by the delete relaxation —
// without the operators that add the fact, the goal is relaxed-unreachable. The same exploration
// orders landmarks: those unreachable without L come after L. The heuristic counts, along a path,
// the landmarks not yet reached (a landmark is reached when it is true and all its predecessors were
// reached) plus the reached goal landmarks that are false again.
#pragma once

#include <cstdint>
#include <vector>

#include "task/deadline.h"
#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

class LandmarkGraph {
 public:
  // Tests at most `max_candidates` facts (each test is one relaxed exploration). A goal agenda, if
  // given, orders the goal landmarks too (a goal counts as reached only after the goals of the
  // earlier entries), like LAMA's reasonable orderings.
  LandmarkGraph(const Task& task, const State& start, const Deadline& deadline,
                const std::vector<std::vector<FactId>>& agenda = {}, int max_candidates = 20000);

  int size() const { return static_cast<int>(facts_.size()); }
  FactId fact(int landmark) const { return facts_[landmark]; }
  const std::vector<int>& predecessors(int landmark) const { return predecessors_[landmark]; }
  bool is_goal(int landmark) const { return is_goal_[landmark]; }

  // Bit-set of reached landmarks.
  using Reached = std::vector<uint64_t>;
  Reached initial_reached(const State& start) const;
  // Landmarks reached on the way to `s` from a state whose reached set is `parent`.
  Reached progress(const Reached& parent, const State& s) const;
  int count(const Reached& reached, const State& s) const;

 private:
  std::vector<FactId> facts_;
  std::vector<std::vector<int>> predecessors_;
  std::vector<char> is_goal_;
};

}  // namespace htamp::task
