// h^2 mutexes, reasonable orderings of landmarks before goals, and the planner's second climb that
// uses them (detours) where the goal agenda alone leads enforced hill-climbing into a corner.
#include <gtest/gtest.h>

#include <algorithm>

#include "task/ff_heuristic.h"
#include "task/ff_planner.h"
#include "task/goal_agenda.h"
#include "task/mutexes.h"
#include "task/reasonable_orderings.h"
#include "task/successor.h"
#include "test_support.h"

namespace htamp::task {
namespace {

using testing::data_file;
using testing::fact;
using testing::load;

bool contains(const std::vector<FactId>& v, FactId f) { return std::find(v.begin(), v.end(), f) != v.end(); }

TEST(Mutexes, BlocksWorldPairs) {
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("blocks-foundation.pddl"));
  const Task& t = l.task;
  State s = initial_state(t);
  MutexTable m(t, s, Deadline{});
  ASSERT_TRUE(m.computed());
  // A block with another on it is not clear; the hand holds one block or none.
  EXPECT_TRUE(m.mutex(fact(t, "clear", {"c"}), fact(t, "on", {"d", "c"})));
  EXPECT_TRUE(m.mutex(fact(t, "holding", {"c"}), fact(t, "handempty", {})));
  EXPECT_TRUE(m.mutex(fact(t, "holding", {"c"}), fact(t, "holding", {"d"})));
  EXPECT_TRUE(m.mutex(fact(t, "on", {"u", "a"}), fact(t, "on", {"u", "k"})));
  EXPECT_TRUE(m.mutex(fact(t, "on", {"a", "d"}), fact(t, "ontable", {"a"})));
  // Facts that can hold together are never reported mutex (start-state pairs included).
  EXPECT_FALSE(m.mutex(fact(t, "clear", {"c"}), fact(t, "clear", {"d"})));
  EXPECT_FALSE(m.mutex(fact(t, "on", {"d", "c"}), fact(t, "on", {"u", "a"})));
  EXPECT_FALSE(m.mutex(fact(t, "on", {"d", "k"}), fact(t, "on", {"c", "u"})));
  EXPECT_FALSE(m.mutex(fact(t, "holding", {"c"}), fact(t, "clear", {"u"})));
  // (on x x) is grounded, but stacking x on itself needs x held and clear at once: h^2 sees it.
  for (FactId f = 0; f < t.num_facts(); ++f) {
    const Fact& fa = t.facts[f];
    bool self_stack = fa.args.size() == 2 && fa.args[0] == fa.args[1];
    EXPECT_EQ(m.reachable(f), !self_stack) << t.fact_name(f);
  }
}

TEST(Mutexes, UnreachableFactIsMutexWithItself) {
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("blocks-foundation.pddl"));
  // From a start where the hand holds nothing and no action exists, only start facts are reachable.
  Task t = l.task;
  t.actions.clear();
  MutexTable m(t, initial_state(t), Deadline{});
  EXPECT_FALSE(m.reachable(fact(t, "holding", {"c"})));
  EXPECT_TRUE(m.reachable(fact(t, "on", {"c", "u"})));
}

TEST(ReasonableOrderings, FoundationBlockMustLeaveTheBlockBelow) {
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("blocks-foundation.pddl"));
  const Task& t = l.task;
  State s = initial_state(t);
  MutexTable m(t, s, Deadline{});
  RelaxedExploration ex(t);
  std::vector<FactId> first = landmarks_to_reach_before(t, m, ex, s, {fact(t, "on", {"d", "c"})}, {}, Deadline{});
  // u must be cleared (c taken off it) before d goes onto c for good: u goes onto a later.
  EXPECT_TRUE(contains(first, fact(t, "clear", {"u"})));
  // Landmarks the goal needs anyway (holding d, clear c) are not detours before it.
  EXPECT_FALSE(contains(first, fact(t, "holding", {"d"})));
  EXPECT_FALSE(contains(first, fact(t, "clear", {"c"})));
  // Once c has left u, nothing more stands in the way of (on d c).
  State later = s;
  for (const char* a : {"(unstack d k)", "(put-down d)", "(unstack k c)", "(put-down k)", "(unstack c u)", "(put-down c)"})
    later = apply(t, later, testing::action(t, a));
  EXPECT_TRUE(landmarks_to_reach_before(t, m, ex, later, {fact(t, "on", {"d", "c"})}, {}, Deadline{}).empty());
}

TEST(FfPlanner, DetoursSolveWhatTheGoalAgendaCannot) {
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("blocks-foundation.pddl"));
  FfHeuristic ff(l.task);
  PlannerOptions o;
  o.max_plateau_evaluations = 30;  // small plateau searches, so that only good guidance gets through
  o.best_first_lists = ff_open_lists();  // without the landmark lists
  o.best_first_lists.push_back({OpenListKey::NoveltyThenFf, false});
  PlannerOptions plain = o;
  plain.reasonable_orderings = false;
  PlannerResult without = plan_with_ff_strategy(l.task, ff, initial_state(l.task), plain);
  EXPECT_TRUE(without.used_fallback);  // the agenda puts d on c while c still stands on u
  PlannerResult with = plan_with_ff_strategy(l.task, ff, initial_state(l.task), o);
  ASSERT_EQ(with.result.status, SearchStatus::Solved);
  EXPECT_TRUE(with.used_reasonable_orderings);
  EXPECT_FALSE(with.used_fallback);
  State s = initial_state(l.task);
  for (ActionId a : with.result.plan) {
    ASSERT_TRUE(is_applicable(l.task, s, a));
    s = apply(l.task, s, a);
  }
  EXPECT_TRUE(is_goal(l.task, s));
}

TEST(FfPlanner, EnforcedHillClimbingOnlyGivesUpInsteadOfFallingBack) {
  // a on b and b on a: EHC fails; without the fall-back nothing is proven (h^2 pruning off, it would
  // prove this at grounding).
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("unsolvable.pddl"), {}, false);
  FfHeuristic ff(l.task);
  PlannerOptions o;
  o.mode = SearchMode::EnforcedHillClimbingOnly;
  PlannerResult r = plan_with_ff_strategy(l.task, ff, initial_state(l.task), o);
  EXPECT_EQ(r.result.status, SearchStatus::Failed);
  EXPECT_FALSE(r.used_fallback);
  o.mode = SearchMode::EnforcedHillClimbing;
  EXPECT_EQ(plan_with_ff_strategy(l.task, ff, initial_state(l.task), o).result.status, SearchStatus::Unsolvable);
}

}  // namespace
}  // namespace htamp::task
