// From the lifted PDDL task to the ground Task FF searches.
//
// Normalization (what FF handles):
//   * formulas to negation normal form (imply removed, negations pushed to atoms), quantifiers
//     expanded over the objects of their types, disjunctions split: a precondition becomes one ground
//     action per disjunct of its DNF; an effect condition becomes one conditional effect per disjunct;
//     a disjunctive goal becomes auxiliary actions that add an artificial goal fact;
//   * conditional effects stay conditional effects (nested whens and foralls are flattened);
//   * negative literals become complement facts (see task.h).
// Grounding by relaxed reachability: parameters are bound in a backtracking search pruned by the
// static atoms and by the atoms reachable so far, iterated to a fixpoint, then the ground actions are
// filtered once more by exact relaxed reachability (conditional effects included). The variables a
// precondition atom introduces are bound together from that atom's matching instances (initial ones for
// a static predicate, reachable ones for a fluent), in the order the product of typed objects would
// visit them: the same ground task without visiting the misses (clutter-40: 1.09 s -> 0.07 s).
// Static facts are compiled away (true ones dropped from preconditions, actions needing false ones
// dropped), and so are facts that no reachable action changes — except the atoms of predicates the
// caller marks as dynamic. HTAMP adds isCrit, UnReach and Infeas atoms during search, which no initial
// state holds and no action adds: for those predicates every atom is treated as possibly true and
// possibly false, so the actions that mention them are kept, with the literals, and the facts exist
// in the Task for the caller to set (Task::find_fact, set_fact in successor.h).
// Finally (without dynamic predicates) h^2 reachability from the initial state (h2_pruning.h) proves
// unsolvable the tasks whose goal it cannot reach, and optionally prunes the task.
#pragma once

#include <cstddef>
#include <set>
#include <string>

#include "pddl/ast.h"
#include "task/deadline.h"
#include "task/h2_pruning.h"
#include "task/task.h"

namespace htamp::task {

struct GroundingOptions {
  std::set<std::string> dynamic_predicates;  // lower-case predicate names
  Deadline deadline;
  // A formula whose DNF would exceed this many literals is refused (InputError) instead of
  // exhausting memory.
  size_t max_dnf_literals = 2000000;
  // After grounding, h^2 reachability (h2_pruning.h): a goal it cannot reach proves the task
  // unsolvable; with h2.prune_actions, actions never applicable and effects never firing go too.
  // Never with dynamic predicates: facts the caller adds during search void the analysis.
  bool h2_pruning = true;
  H2PruningOptions h2;
};

struct GroundingStatistics {
  long candidate_bindings = 0;  // parameter bindings that passed the pruning
  int reachability_passes = 0;
  int ground_actions = 0;
  int facts = 0;
  H2PruningStatistics h2;
};

// Throws InputError for unknown dynamic predicates or formulas too large to normalize, and
// TimeoutError when the deadline expires.
Task ground(const pddl::Domain& domain, const pddl::Problem& problem, const GroundingOptions& options = {},
            GroundingStatistics* statistics = nullptr);

}  // namespace htamp::task
