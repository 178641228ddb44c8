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
  MutexTable() = default;
  // Tasks with more than `max_facts` facts get no table (n^2 bits): then nothing is mutex, which is
  // still sound.
  MutexTable(const Task& task, const State& start, const Deadline& deadline, int max_facts = 20000);

  bool computed() const { return n_ > 0; }
  // True only if no state reachable from the start holds both (a == b: f itself is unreachable).
  bool mutex(FactId a, FactId b) const {
    return n_ > 0 && !((pairs_[static_cast<size_t>(a) * words_ + (b >> 6)] >> (b & 63)) & 1u);
  }
  bool reachable(FactId f) const { return !mutex(f, f); }
  // No two of `facts` (nor one of them alone) are mutex.
  bool pairwise_reachable(const std::vector<FactId>& facts) const;

 private:
  friend class H2Reachability;
  int n_ = 0;
  size_t words_ = 0;
  std::vector<uint64_t> pairs_;  // row a, bit b: the pair {a, b} is reachable (kept symmetric)
};

// The h^2 fixpoint of a task compiled once (its actions as parts with their certain deletes and
// co-added facts) and run from any number of start states — dead-end checks run it per search state.
class H2Reachability {
 public:
  explicit H2Reachability(const Task& task, int max_facts = 20000);
  bool usable() const { return n_ > 0; }

  MutexTable run(const State& start, const Deadline& deadline) const;
  // True if `facts` are pairwise h^2-reachable from `start`; stops as soon as they are, so a live
  // state costs less than a full fixpoint. False (a proof of a dead end) only after the fixpoint.
  bool pairwise_reachable_from(const State& start, const std::vector<FactId>& facts, const Deadline& deadline) const;

 private:
  struct Part {
    std::vector<FactId> pre;  // precondition (and effect condition)
    std::vector<FactId> add;  // facts this part makes true
    std::vector<FactId> del;  // facts certainly false afterwards when this part fires
    int action = 0;           // index into co_added_
  };
  // Runs the fixpoint into `table`; with `stop_facts`, returns early once they are pairwise reachable.
  void fixpoint(MutexTable& table, const State& start, const Deadline& deadline,
                const std::vector<FactId>* stop_facts) const;

  int n_ = 0;
  size_t words_ = 0;
  std::vector<Part> parts_;
  std::vector<std::vector<uint64_t>> co_added_;  // per action: every fact it may add (all effects firing)
};

}  // namespace htamp::task
