// Pairwise mutexes by h^2 reachability (Haslum and Geffner 2000): a pair of facts is reachable if it
// holds in the start state, or some action can make both true — adding both, or adding one while the
// other, true together with the action's precondition, survives it. Pairs never found reachable are
// mutex: no state reachable from the start contains both. Sound by construction (conditional
// effects are over-approximated: every effect may fire, only certain deletes count).
//
// Used where the delete relaxation is blind to interference: "achieving g now would make A
// impossible without destroying g" (reasonable orderings, reasonable_orderings.h).
#pragma once

#include <cstdint>
#include <vector>

#include "task/deadline.h"
#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

class MutexTable {
 public:
  // Tasks with more than `max_facts` facts get no table (n^2 bits): then nothing is mutex, which is
  // still sound.
  MutexTable(const Task& task, const State& start, const Deadline& deadline, int max_facts = 20000);

  bool computed() const { return n_ > 0; }
  // True only if no state reachable from the start holds both (a == b: f itself is unreachable).
  bool mutex(FactId a, FactId b) const {
    return n_ > 0 && !((pairs_[static_cast<size_t>(a) * words_ + (b >> 6)] >> (b & 63)) & 1u);
  }
  bool reachable(FactId f) const { return !mutex(f, f); }

 private:
  int n_ = 0;
  size_t words_ = 0;
  std::vector<uint64_t> pairs_;  // row a, bit b: the pair {a, b} is reachable (kept symmetric)
};

}  // namespace htamp::task
