// h^2 pruning at grounding and h^2 dead-end detection in best-first search, on a two-passenger
// elevator: both wait on the middle floor and board together (a stop boards everyone waiting), one
// may only ride up, the other rides down and may not be in the lift at the top floor. The delete
// relaxation sees no problem; h^2 sees that the pair cannot be split.
#include <gtest/gtest.h>

#include "task/best_first_search.h"
#include "task/ff_heuristic.h"
#include "task/ff_planner.h"
#include "task/h2_pruning.h"
#include "task/plan_validator.h"
#include "task/successor.h"
#include "test_support.h"

namespace htamp::task {
namespace {

const char* kDomain =
    "(define (domain lift) (:requirements :adl)"
    " (:types passenger floor - object going_up - passenger)"
    " (:predicates (origin ?p - passenger ?f - floor) (destin ?p - passenger ?f - floor)"
    "  (no-access ?p - passenger ?f - floor) (above ?f1 - floor ?f2 - floor)"
    "  (boarded ?p - passenger) (served ?p - passenger) (lift-at ?f - floor))"
    " (:action stop :parameters (?f - floor)"
    "  :precondition (and (lift-at ?f) (forall (?p - passenger) (imply (no-access ?p ?f) (not (boarded ?p)))))"
    "  :effect (and (forall (?p - passenger) (when (and (boarded ?p) (destin ?p ?f)) (and (not (boarded ?p)) (served ?p))))"
    "               (forall (?p - passenger) (when (and (origin ?p ?f) (not (served ?p))) (boarded ?p)))))"
    " (:action up :parameters (?f1 - floor ?f2 - floor)"
    "  :precondition (and (lift-at ?f1) (above ?f1 ?f2)) :effect (and (lift-at ?f2) (not (lift-at ?f1))))"
    " (:action down :parameters (?f1 - floor ?f2 - floor)"
    "  :precondition (and (lift-at ?f1) (above ?f2 ?f1) (forall (?p - going_up) (not (boarded ?p))))"
    "  :effect (and (lift-at ?f2) (not (lift-at ?f1)))))";

// `blocked`: the down passenger may not be at the top floor, which makes the task unsolvable.
std::string problem(bool blocked) {
  return std::string(
             "(define (problem two) (:domain lift) (:objects f0 f1 f2 - floor up - going_up dn - passenger)"
             " (:init (above f0 f1) (above f0 f2) (above f1 f2) (origin up f1) (destin up f2)"
             "  (origin dn f1) (destin dn f0) (lift-at f0)") +
         (blocked ? " (no-access dn f2)" : "") + ") (:goal (and (served up) (served dn))))";
}

bool relaxed_dead_end_at_start(const Task& t) {
  FfHeuristic ff(t);
  return ff.evaluate(initial_state(t)).dead_end;
}

TEST(H2Pruning, ProvesTheInseparablePairUnsolvableAtGrounding) {
  testing::Loaded relaxed = testing::load_text(kDomain, problem(true), {}, false);
  EXPECT_FALSE(relaxed_dead_end_at_start(relaxed.task));  // the relaxation is fooled

  testing::Loaded l = testing::load_text(kDomain, problem(true));
  EXPECT_EQ(l.task.num_actions(), 0);
  EXPECT_TRUE(relaxed_dead_end_at_start(l.task));
  FfHeuristic ff(l.task);
  PlannerResult r = plan_with_ff_strategy(l.task, ff, initial_state(l.task), PlannerOptions{});
  EXPECT_EQ(r.result.status, SearchStatus::Unsolvable);
  EXPECT_EQ(r.result.statistics.expanded, 0);
}

TEST(H2Pruning, KeepsTheSolvableVariantSolvable) {
  testing::Loaded l = testing::load_text(kDomain, problem(false));
  ASSERT_GT(l.task.num_actions(), 0);
  FfHeuristic ff(l.task);
  PlannerResult r = plan_with_ff_strategy(l.task, ff, initial_state(l.task), PlannerOptions{});
  ASSERT_EQ(r.result.status, SearchStatus::Solved);
  std::vector<PlanStep> steps;
  for (ActionId a : r.result.plan) {
    PlanStep s;
    s.action = l.task.schema_names[l.task.actions[a].schema];
    for (int o : l.task.actions[a].args) s.args.push_back(l.task.object_names[o]);
    steps.push_back(s);
  }
  EXPECT_TRUE(validate_plan(l.domain, l.problem, steps).valid);
}

TEST(H2Pruning, PrunesWhatNoReachableStateAllows) {
  // stack x x needs holding x and clear x together: mutex, so it goes, and unstack x x with it.
  testing::Loaded b = testing::load(testing::data_file("blocks-domain.pddl"), testing::data_file("blocks-3.pddl"));
  EXPECT_EQ(b.task.num_actions(), 24);  // by default only an unreachable goal changes the task
  GroundingOptions o;
  o.h2.prune_actions = true;
  Task t = ground(b.domain, b.problem, o);
  EXPECT_EQ(t.num_actions(), 24 - 6);
  EXPECT_THROW(testing::action(t, "(stack a a)"), std::runtime_error);
  // a on b and b on a: mutex goals.
  Task u = testing::load(testing::data_file("blocks-domain.pddl"), testing::data_file("unsolvable.pddl")).task;
  EXPECT_EQ(u.num_actions(), 0);
  EXPECT_TRUE(relaxed_dead_end_at_start(u));
}

TEST(H2Pruning, CompilesEachFiringChoiceIntoAnOperator) {
  testing::Loaded l = testing::load_text(kDomain, problem(false), {}, false);
  ActionId stop = testing::action(l.task, "(stop f1)");
  // Two boarding effects (condition not-served), nobody to leave at f1: fire or not, for each.
  ASSERT_EQ(l.task.actions[stop].conditional.size(), 2u);
  Task view = compile_conditional_effects(l.task, 256);
  int operators = 0;
  for (const GroundAction& a : view.actions) {
    EXPECT_TRUE(a.conditional.empty());
    if (a.schema == l.task.actions[stop].schema && a.args == l.task.actions[stop].args) ++operators;
  }
  EXPECT_EQ(operators, 4);
  // Every primary fact has a complement in the view, true exactly when the fact is false initially.
  State s = initial_state(view);
  for (FactId f = 0; f < l.task.num_facts(); ++f) {
    if (view.facts[f].is_complement) continue;
    ASSERT_GE(view.facts[f].complement, 0);
    EXPECT_NE(s.test(f), s.test(view.facts[f].complement));
  }
  // With a budget of 2 choices the stop at f1 (4 choices) keeps its conditional effects.
  Task coarse = compile_conditional_effects(l.task, 2);
  int kept = 0;
  for (const GroundAction& a : coarse.actions)
    if (a.schema == l.task.actions[stop].schema && a.args == l.task.actions[stop].args) {
      ++kept;
      EXPECT_EQ(a.conditional.size(), 2u);
    }
  EXPECT_EQ(kept, 1);
}

TEST(H2DeadEnds, BestFirstSearchStopsAtTheDeadStart) {
  testing::Loaded blocked = testing::load_text(kDomain, problem(true), {}, false);
  H2DeadEndDetector detector(blocked.task);
  EXPECT_TRUE(detector.dead_end(initial_state(blocked.task), blocked.task.goal, Deadline()));
  testing::Loaded open = testing::load_text(kDomain, problem(false), {}, false);
  H2DeadEndDetector open_detector(open.task);
  EXPECT_FALSE(open_detector.dead_end(initial_state(open.task), open.task.goal, Deadline()));

  FfHeuristic ff(blocked.task);
  BestFirstOptions with;
  SearchResult r = greedy_best_first_search(blocked.task, ff, initial_state(blocked.task), with);
  EXPECT_EQ(r.status, SearchStatus::Unsolvable);
  EXPECT_EQ(r.statistics.expanded, 0);
  BestFirstOptions without;
  without.h2_dead_ends = false;
  SearchResult e = greedy_best_first_search(blocked.task, ff, initial_state(blocked.task), without);
  EXPECT_EQ(e.status, SearchStatus::Unsolvable);
  EXPECT_GT(e.statistics.expanded, 0);
}

}  // namespace
}  // namespace htamp::task
