// Enforced hill-climbing, greedy best-first search and FF's combination of both: plans, proofs of
// unsolvability, time-outs, determinism, and the hooks for HTAMP (refused transitions, checked
// relaxed plans).
#include <gtest/gtest.h>

#include <initializer_list>

#include "task/best_first_search.h"
#include "task/checked_heuristic.h"
#include "task/enforced_hill_climbing.h"
#include "task/ff_heuristic.h"
#include "task/ff_planner.h"
#include "task/novelty.h"
#include "task/plan_validator.h"
#include "task/successor.h"
#include "test_support.h"

namespace htamp::task {
namespace {

using testing::data_file;
using testing::load;

// Applies the plan to the ground task; true if every step is applicable and the goal holds.
bool reaches_goal(const Task& t, const std::vector<ActionId>& plan) {
  State s = initial_state(t);
  for (ActionId a : plan) {
    if (!is_applicable(t, s, a)) return false;
    s = apply(t, s, a);
  }
  return is_goal(t, s);
}

bool valid_in_pddl(const testing::Loaded& l, const std::vector<ActionId>& plan) {
  std::vector<PlanStep> steps;
  for (ActionId a : plan_without_auxiliary(l.task, plan)) {
    PlanStep s;
    s.action = l.task.schema_names[l.task.actions[a].schema];
    for (int o : l.task.actions[a].args) s.args.push_back(l.task.object_names[o]);
    steps.push_back(s);
  }
  return validate_plan(l.domain, l.problem, steps).valid;
}

TEST(EnforcedHillClimbing, SolvesSussman) {
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("blocks-3.pddl"));
  FfHeuristic ff(l.task);
  SearchResult r = enforced_hill_climbing(l.task, ff, initial_state(l.task), EhcOptions{});
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_TRUE(reaches_goal(l.task, r.plan));
  EXPECT_TRUE(valid_in_pddl(l, r.plan));
  EXPECT_GE(r.plan.size(), 6u);  // 6 is optimal
  EXPECT_GT(r.statistics.evaluated, 0);
}

TEST(EnforcedHillClimbing, HelpfulActionsOnlyOrAllActions) {
  testing::Loaded l = load(data_file("gripper-domain.pddl"), data_file("gripper-4.pddl"));
  FfHeuristic ff(l.task);
  EhcOptions all;
  all.helpful_actions_only = false;
  SearchResult pruned = enforced_hill_climbing(l.task, ff, initial_state(l.task), EhcOptions{});
  SearchResult full = enforced_hill_climbing(l.task, ff, initial_state(l.task), all);
  ASSERT_EQ(pruned.status, SearchStatus::Solved);
  ASSERT_EQ(full.status, SearchStatus::Solved);
  EXPECT_TRUE(reaches_goal(l.task, pruned.plan));
  EXPECT_TRUE(reaches_goal(l.task, full.plan));
  EXPECT_LE(pruned.statistics.generated, full.statistics.generated);
}

TEST(EnforcedHillClimbing, RelaxedDeadEndAtStartIsUnsolvable) {
  testing::Loaded l = testing::load_text(
      "(define (domain d) (:predicates (p) (q)) (:action a :precondition (q) :effect (p)))",
      "(define (problem x) (:domain d) (:init) (:goal (p)))");
  FfHeuristic ff(l.task);
  SearchResult r = enforced_hill_climbing(l.task, ff, initial_state(l.task), EhcOptions{});
  EXPECT_EQ(r.status, SearchStatus::Unsolvable);
  EXPECT_EQ(r.statistics.expanded, 0);
}

TEST(EnforcedHillClimbing, GivesUpWhereOnlyCompleteSearchProves) {
  // a on b and b on a: relaxed-solvable, really unsolvable. EHC fails; best-first search exhausts the
  // 5 reachable states and proves it. (h^2 pruning at grounding and the projections, off here, prove it
  // too.)
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("unsolvable.pddl"), {}, false);
  FfHeuristic ff(l.task);
  EXPECT_EQ(enforced_hill_climbing(l.task, ff, initial_state(l.task), EhcOptions{}).status, SearchStatus::Failed);
  PlannerOptions o;
  o.pattern_dead_ends = false;
  PlannerResult r = plan_with_ff_strategy(l.task, ff, initial_state(l.task), o);
  EXPECT_EQ(r.result.status, SearchStatus::Unsolvable);
  EXPECT_TRUE(r.used_fallback);
}

TEST(BestFirstSearch, SolvesGripperAndSussman) {
  for (const char* problem : {"gripper-4.pddl", "blocks-3.pddl"}) {
    std::string domain = std::string(problem).rfind("gripper", 0) == 0 ? "gripper-domain.pddl" : "blocks-domain.pddl";
    testing::Loaded l = load(data_file(domain), data_file(problem));
    FfHeuristic ff(l.task);
    SearchResult r = greedy_best_first_search(l.task, ff, initial_state(l.task), BestFirstOptions{});
    ASSERT_EQ(r.status, SearchStatus::Solved) << problem;
    EXPECT_TRUE(reaches_goal(l.task, r.plan)) << problem;
    EXPECT_TRUE(valid_in_pddl(l, r.plan)) << problem;
  }
}

TEST(BestFirstSearch, ProvesUnsolvableByExhaustion) {
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("unsolvable.pddl"), {}, false);
  FfHeuristic ff(l.task);
  BestFirstOptions o;
  o.h2_dead_ends = false;  // which sees it at the start
  SearchResult r = greedy_best_first_search(l.task, ff, initial_state(l.task), o);
  EXPECT_EQ(r.status, SearchStatus::Unsolvable);
  // States: both on the table, holding a, holding b, a on b, b on a.
  EXPECT_EQ(r.statistics.expanded, 5);
}

TEST(BestFirstSearch, WithoutHelpfulActionsAlsoSolves) {
  testing::Loaded l = load(data_file("adl-domain.pddl"), data_file("adl-problem.pddl"));
  FfHeuristic ff(l.task);
  BestFirstOptions o;
  o.open_lists = {{OpenListKey::FfHeuristic, false}};  // no preferred list: helpful actions unused
  SearchResult r = greedy_best_first_search(l.task, ff, initial_state(l.task), o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_TRUE(valid_in_pddl(l, r.plan));
}

State state_with(int n, std::initializer_list<FactId> facts) {
  State s(n);
  for (FactId f : facts) s.set(f);
  return s;
}

TEST(Novelty, NewFactThenNewPairThenNothingNew) {
  NoveltyTable t(4);
  EXPECT_EQ(t.record(state_with(4, {0, 1}), 0), 1);
  EXPECT_EQ(t.record(state_with(4, {0, 1}), 0), 3);  // seen
  EXPECT_EQ(t.record(state_with(4, {2}), 0), 1);     // fact 2 is new
  EXPECT_EQ(t.record(state_with(4, {0, 2}), 0), 2);  // both facts seen, the pair not
  EXPECT_EQ(t.record(state_with(4, {0, 2}), 0), 3);
  EXPECT_EQ(t.record(state_with(4, {1}), 0), 3);
  // Another partition has seen nothing.
  EXPECT_EQ(t.record(state_with(4, {0, 1}), 5), 1);
  EXPECT_EQ(t.record(state_with(4, {2}), 5), 1);
  EXPECT_EQ(t.record(state_with(4, {1, 2}), 5), 2);
  EXPECT_EQ(t.record(state_with(4, {1, 2}), 0), 2);  // partition 0 had 1 and 2, never together
  EXPECT_EQ(t.record(state_with(4, {0, 1, 2}), 0), 3);
}

TEST(Novelty, WithoutPairsOnlyNewFactsCount) {
  NoveltyTable t(4, /*max_pair_facts=*/3);
  EXPECT_EQ(t.record(state_with(4, {0, 1}), 0), 1);
  EXPECT_EQ(t.record(state_with(4, {2}), 0), 1);
  EXPECT_EQ(t.record(state_with(4, {0, 2}), 0), 3);  // a new pair, not tracked
  EXPECT_EQ(t.record(state_with(4, {3}), 0), 1);
}

TEST(BestFirstSearch, WithNoveltyListSolvesAndIsDeterministic) {
  for (const char* problem : {"gripper-4.pddl", "blocks-3.pddl"}) {
    std::string domain = std::string(problem).rfind("gripper", 0) == 0 ? "gripper-domain.pddl" : "blocks-domain.pddl";
    testing::Loaded l = load(data_file(domain), data_file(problem));
    FfHeuristic ff(l.task);
    BestFirstOptions o;
    o.open_lists.push_back({OpenListKey::NoveltyThenFf, false});
    SearchResult a = greedy_best_first_search(l.task, ff, initial_state(l.task), o);
    SearchResult b = greedy_best_first_search(l.task, ff, initial_state(l.task), o);
    ASSERT_EQ(a.status, SearchStatus::Solved) << problem;
    EXPECT_TRUE(reaches_goal(l.task, a.plan)) << problem;
    EXPECT_TRUE(valid_in_pddl(l, a.plan)) << problem;
    EXPECT_EQ(a.plan, b.plan) << problem;
    EXPECT_EQ(a.statistics.expanded, b.statistics.expanded) << problem;
  }
}

TEST(BestFirstSearch, WithNoveltyListStillProvesUnsolvable) {
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("unsolvable.pddl"), {}, false);
  FfHeuristic ff(l.task);
  BestFirstOptions o;
  o.h2_dead_ends = false;
  o.open_lists.push_back({OpenListKey::NoveltyThenFf, false});
  SearchResult r = greedy_best_first_search(l.task, ff, initial_state(l.task), o);
  EXPECT_EQ(r.status, SearchStatus::Unsolvable);
  EXPECT_EQ(r.statistics.expanded, 5);
}

TEST(Planner, DeterministicPlans) {
  testing::Loaded l = load(data_file("gripper-domain.pddl"), data_file("gripper-4.pddl"));
  FfHeuristic ff1(l.task), ff2(l.task);
  for (SearchMode mode : {SearchMode::EnforcedHillClimbing, SearchMode::BestFirst}) {
    PlannerOptions o;
    o.mode = mode;
    PlannerResult a = plan_with_ff_strategy(l.task, ff1, initial_state(l.task), o);
    PlannerResult b = plan_with_ff_strategy(l.task, ff2, initial_state(l.task), o);
    EXPECT_EQ(a.result.plan, b.result.plan);
    EXPECT_EQ(a.result.statistics.evaluated, b.result.statistics.evaluated);
  }
}

TEST(Planner, ExpiredDeadlineIsATimeout) {
  testing::Loaded l = load(data_file("gripper-domain.pddl"), data_file("gripper-4.pddl"));
  FfHeuristic ff(l.task);
  for (SearchMode mode : {SearchMode::EnforcedHillClimbing, SearchMode::BestFirst}) {
    PlannerOptions o;
    o.mode = mode;
    o.deadline = Deadline(1e-9);
    EXPECT_EQ(plan_with_ff_strategy(l.task, ff, initial_state(l.task), o).result.status, SearchStatus::Timeout);
  }
}

TEST(Planner, GoalAgendaOrdersTowersBottomUp) {
  testing::Loaded l = load(data_file("blocks-domain.pddl"), data_file("blocks-3.pddl"));
  FfHeuristic ff(l.task);
  PlannerResult r = plan_with_ff_strategy(l.task, ff, initial_state(l.task), PlannerOptions{});
  ASSERT_EQ(r.result.status, SearchStatus::Solved);
  EXPECT_FALSE(r.used_fallback);
  EXPECT_TRUE(valid_in_pddl(l, r.result.plan));
}

// Refuses the first attempt at one action without naming a fact: the search must not try that
// transition again and finds another way.
class RefuseOnce : public TransitionValidator {
 public:
  explicit RefuseOnce(ActionId a) : refused_(a) {}
  TransitionCheck check(const State&, ActionId a, const State&) override {
    if (a == refused_ && !done_) {
      done_ = true;
      return TransitionCheck{false, {}};
    }
    return {};
  }
  bool done_ = false;

 private:
  ActionId refused_;
};

TEST(Planner, RefusedTransitionIsAvoidedAndSearchResumes) {
  testing::Loaded l = load(data_file("gripper-domain.pddl"), data_file("gripper-4.pddl"));
  FfHeuristic ff(l.task);
  ActionId pick = testing::action(l.task, "(pick ball1 rooma left)");
  for (SearchMode mode : {SearchMode::EnforcedHillClimbing, SearchMode::BestFirst}) {
    RefuseOnce validator(pick);
    PlannerOptions o;
    o.mode = mode;
    o.validator = &validator;
    PlannerResult r = plan_with_ff_strategy(l.task, ff, initial_state(l.task), o);
    ASSERT_EQ(r.result.status, SearchStatus::Solved);
    EXPECT_TRUE(validator.done_);
    EXPECT_GE(r.result.statistics.rejected_transitions, 1);
    EXPECT_TRUE(reaches_goal(l.task, r.result.plan));
    EXPECT_NE(r.result.plan.front(), pick);
  }
}

}  // namespace
}  // namespace htamp::task
