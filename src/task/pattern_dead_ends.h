// Projections (pattern abstractions) of the ground task as a sound dead-end detector.
//
// A pattern is a set P of facts, closed under complements; an abstract state is the values of P's
// facts. An action projects to P by keeping the precondition literals over P (dropping the others
// only relaxes it), its effects on P, and its conditional effects that touch P: one whose condition
// lies inside P fires exactly when the condition holds; one whose condition leaves P may fire or not
// when its part inside P holds (both successors are explored). Every concrete path then maps to a
// path of the abstraction, so an abstract state that cannot reach the projected goal is the image
// only of concrete dead ends, and a projected start state that cannot reach it proves the task has
// no plan.
//
// Patterns, chosen without looking at the domain: let G be the objects named in goal facts. For a
// set S of at most `max_objects` of them, P is every fact none of whose arguments is in G \ S (what
// no goal object is named in — a lift's position — and everything about the objects of S). The empty
// set, every single object and every pair are tried; a larger set only when one of its subsets one
// smaller has dead abstract states (interactions build on interactions). A pattern is kept only with
// the dead abstract states that no kept pattern over a subset of its objects already recognizes.
// Supersets of a pattern whose abstraction is too large are skipped (a superset's abstraction is at
// least as large). All work is counted (abstract transitions, projected literals) against a budget,
// so the result does not depend on the machine's speed.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "task/deadline.h"
#include "task/state.h"
#include "task/task.h"

namespace htamp::task {

struct PatternDeadEndOptions {
  int max_objects = 3;
  long max_abstract_states = 20000;  // per pattern; larger abstractions are dropped
  long work_budget = 400'000'000;    // abstract transitions and projected literals, over all patterns
  int max_uncertain_effects = 8;     // per projected action (2^n successors); more: pattern dropped
};

struct PatternDeadEndStatistics {
  int patterns_tried = 0;
  int patterns_kept = 0;
  long abstract_states = 0;       // summed over the patterns tried
  long dead_abstract_states = 0;  // in the kept patterns
  long work = 0;
  bool budget_exhausted = false;
  bool start_dead = false;  // proven: no plan
  double seconds = 0;
};

class PatternDeadEnds {
 public:
  // Throws TimeoutError when the deadline expires.
  PatternDeadEnds(const Task& task, const State& start, const Deadline& deadline,
                  const PatternDeadEndOptions& options = {});

  // The start state's projection on some pattern cannot reach the goal: the task has no plan.
  bool start_dead() const { return statistics_.start_dead; }
  // Some pattern's abstraction of `s` cannot reach the goal: no plan from `s`.
  bool dead_end(const State& s) const;
  bool active() const { return !patterns_.empty(); }
  const PatternDeadEndStatistics& statistics() const { return statistics_; }

  static constexpr int kMaxPatternFacts = 256;
  struct Bits {
    std::array<uint64_t, kMaxPatternFacts / 64> w{};
    bool operator==(const Bits& o) const { return w == o.w; }
    bool operator<(const Bits& o) const { return w < o.w; }
  };

 private:
  class Builder;  // pattern_dead_ends.cpp
  struct Pattern {
    std::vector<std::pair<FactId, int>> object_facts;  // concrete fact, local bit (after the common ones)
    std::vector<Bits> dead;                            // sorted
  };
  Bits project_common(const State& s) const;
  static bool recognizes(const Pattern& p, const Bits& common, const State& s);

  std::vector<std::pair<FactId, int>> common_facts_;  // facts about no goal object, same bits in every pattern
  std::vector<Pattern> patterns_;
  PatternDeadEndStatistics statistics_;
};

}  // namespace htamp::task
