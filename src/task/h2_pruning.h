// Pruning a ground task by h^2 (pairwise) reachability from its initial state, and the proof of
// unsolvability that comes with it: a goal fact that is unreachable, or two goal facts that are
// mutex, mean no plan exists.
//
// The pairs come from MutexTable (mutexes.h), run on a STRIPS view of the task in which every
// conditional effect is compiled away: one operator per choice of which effects fire, each
// non-firing effect witnessed by a false condition literal. h^2 over that view knows that an effect
// whose condition holds must fire (in elevators: every waiting passenger boards at a stop), which the
// conditional form over-approximates. Actions with too many choices keep their conditional effects
// (MutexTable over-approximates them, still sound).
//
// Pruning keeps the task equivalent on every state reachable from the start: only actions whose
// precondition holds in no such state (an unreachable fact or a mutex pair in it) and conditional
// effects that never fire are removed. Fact ids do not change.
#pragma once

#include <memory>

#include <vector>

#include "task/deadline.h"
#include "task/mutexes.h"
#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

struct H2PruningOptions {
  // An action whose effects give more firing choices than this keeps its conditional effects.
  int max_variants_per_action = 256;
  // No pruning (not even an attempt) when the STRIPS view would exceed these sizes.
  int max_facts = 6000;
  long max_operators = 200000;
  // Time allowed for the h^2 fixpoint; when it runs out, the task is left as it is.
  double budget_seconds = 5.0;
  // Also remove the actions and effects h^2 proves useless. Off by default: measured on elevator,
  // the smaller task misleads enforced hill-climbing more often than it helps (instances 110, 125
  // fall back to best-first search); the proof of an unreachable goal is always made.
  bool prune_actions = false;
};

struct H2PruningStatistics {
  bool computed = false;          // h^2 ran to its fixpoint
  bool goal_unreachable = false;  // proven: the task has no plan (the task was emptied)
  int unreachable_facts = 0;
  int pruned_actions = 0;
  int pruned_effects = 0;
  long operators = 0;  // of the STRIPS view
  double seconds = 0;
};

// Dead-end detection by h^2 from a state: the state is a dead end if a goal fact is h^2-unreachable
// from it or two goal facts are h^2-mutex from it. Sees interactions the delete relaxation misses (a
// passenger who boarded with one who must travel the other way). Costs one h^2 fixpoint per call.
class H2DeadEndDetector {
 public:
  H2DeadEndDetector(const Task& task, int max_variants_per_action = 256);
  bool dead_end(const State& s, const std::vector<FactId>& goal, const Deadline& deadline) const;
  int view_facts() const { return view_.num_facts(); }

 private:
  const Task& task_;
  Task view_;
  H2Reachability h2_;  // over view_, compiled once
};

// H2DeadEndDetector as a search uses it: only on tasks with at most `max_facts` facts (in the view)
// and none of them dynamic (facts learned during search are outside h^2's model), and dropped for good
// once the first `probe` checks have found no dead end — deterministic, and nearly free where h_FF
// already sees every dead end. One object may serve several searches in a row.
class ProbedH2DeadEnds {
 public:
  ProbedH2DeadEnds(const Task& task, int max_facts, long probe);
  bool active() const { return detector_ != nullptr; }
  bool dead_end(const State& s, const std::vector<FactId>& goal, const Deadline& deadline);
  long checks() const { return checks_; }
  long dead_ends() const { return dead_; }

 private:
  std::unique_ptr<H2DeadEndDetector> detector_;
  long probe_ = 0, checks_ = 0, dead_ = 0;
};

// The STRIPS view h^2 runs on: the same facts (same ids) plus a complement for every primary fact
// that has none, and every action whose firing choices are few enough split into one conditional-free
// operator per choice (see above). Exposed for tests.
Task compile_conditional_effects(const Task& task, int max_variants_per_action);

// Prunes `task` in place. When the goal is unreachable the task is replaced by one whose goal no
// action can reach (no actions, goal "goal-impossible"), which every search then reports as
// unsolvable at once. Throws TimeoutError only if `deadline` itself expires.
H2PruningStatistics prune_by_h2(Task& task, const Deadline& deadline, const H2PruningOptions& options = {});

}  // namespace htamp::task
