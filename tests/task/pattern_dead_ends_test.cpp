// Projection dead-end detection on a small elevator: a nonstop passenger (the lift stops only at its
// destination while it rides) and a going-up passenger (the lift may not go down while it rides).
// Boarding both together strands the going-up one: the nonstop one allows no stop before its floor,
// above the other's. Seeing it takes three facts at once (lift at f2, u aboard, ns not aboard), which
// h^2 over pairs and the delete relaxation miss; the projection onto the two passengers sees it.
#include <gtest/gtest.h>

#include "task/ff_heuristic.h"
#include "task/ff_planner.h"
#include "task/h2_pruning.h"
#include "task/pattern_dead_ends.h"
#include "task/plan_validator.h"
#include "task/successor.h"
#include "test_support.h"

namespace htamp::task {
namespace {

const char* kDomain =
    "(define (domain lift) (:requirements :adl)"
    " (:types passenger floor - object going_up going_nonstop - passenger)"
    " (:predicates (origin ?p - passenger ?f - floor) (destin ?p - passenger ?f - floor)"
    "  (above ?f1 - floor ?f2 - floor) (boarded ?p - passenger) (served ?p - passenger) (lift-at ?f - floor))"
    " (:action stop :parameters (?f - floor)"
    "  :precondition (and (lift-at ?f) (forall (?p - going_nonstop) (imply (boarded ?p) (destin ?p ?f))))"
    "  :effect (and (forall (?p - passenger) (when (and (boarded ?p) (destin ?p ?f)) (and (not (boarded ?p)) (served ?p))))"
    "               (forall (?p - passenger) (when (and (origin ?p ?f) (not (served ?p))) (boarded ?p)))))"
    " (:action up :parameters (?f1 - floor ?f2 - floor)"
    "  :precondition (and (lift-at ?f1) (above ?f1 ?f2)) :effect (and (lift-at ?f2) (not (lift-at ?f1))))"
    " (:action down :parameters (?f1 - floor ?f2 - floor)"
    "  :precondition (and (lift-at ?f1) (above ?f2 ?f1) (forall (?p - going_up) (not (boarded ?p))))"
    "  :effect (and (lift-at ?f2) (not (lift-at ?f1)))))";

// ns rides f1 -> f3 nonstop, u rides up to f2 from `u_origin`. From f1 (with ns): unsolvable.
std::string problem(const std::string& u_origin) {
  const std::string head =
      "(define (problem pair) (:domain lift) (:objects f0 f1 f2 f3 - floor u - going_up ns - going_nonstop)"
      " (:init (above f0 f1) (above f0 f2) (above f0 f3) (above f1 f2) (above f1 f3) (above f2 f3)"
      "  (origin ns f1) (destin ns f3) (destin u f2) (lift-at f0) (origin u ";
  const std::string tail = ")) (:goal (and (served ns) (served u))))";
  return head + u_origin + tail;
}

State after(const Task& task, const std::vector<std::string>& steps) {
  State s = initial_state(task);
  for (const std::string& step : steps) {
    ActionId a = testing::action(task, step);
    EXPECT_TRUE(is_applicable(task, s, a)) << step;
    s = apply(task, s, a);
  }
  return s;
}

TEST(PatternDeadEnds, ProveTheStrandedPassengerUnsolvableWhereH2DoesNot) {
  testing::Loaded l = testing::load_text(kDomain, problem("f1"));
  ASSERT_GT(l.task.num_actions(), 0);  // h^2 at grounding found no proof
  const State start = initial_state(l.task);
  EXPECT_FALSE(H2DeadEndDetector(l.task).dead_end(start, l.task.goal, Deadline()));
  FfHeuristic ff(l.task);
  EXPECT_FALSE(ff.evaluate(start).dead_end);

  PatternDeadEnds patterns(l.task, start, Deadline());
  EXPECT_TRUE(patterns.start_dead());
  EXPECT_TRUE(patterns.dead_end(start));
  EXPECT_GE(patterns.statistics().patterns_kept, 1);

  PlannerResult r = plan_with_ff_strategy(l.task, ff, start, PlannerOptions{});
  EXPECT_EQ(r.result.status, SearchStatus::Unsolvable);
  EXPECT_GE(r.pattern_rounds, 1);
  EXPECT_TRUE(r.patterns.start_dead);
}

TEST(PatternDeadEnds, RecognizeTheDeadEndOfBoardingBothTogether) {
  testing::Loaded l = testing::load_text(kDomain, problem("f0"));
  const State start = initial_state(l.task);
  PatternDeadEnds patterns(l.task, start, Deadline());
  EXPECT_FALSE(patterns.start_dead());
  ASSERT_TRUE(patterns.active());

  // u boards at f0, the lift picks ns up on the way: both aboard, u stranded.
  State stranded = after(l.task, {"(stop f0)", "(up f0 f1)", "(stop f1)"});
  EXPECT_TRUE(patterns.dead_end(stranded));
  FfHeuristic ff(l.task);
  EXPECT_FALSE(ff.evaluate(stranded).dead_end);

  // Passing f1 without stopping is fine, and so is every state of the plan.
  EXPECT_FALSE(patterns.dead_end(after(l.task, {"(stop f0)", "(up f0 f1)"})));
  const std::vector<std::string> plan = {"(stop f0)", "(up f0 f2)", "(stop f2)", "(down f2 f1)", "(stop f1)",
                                         "(up f1 f3)", "(stop f3)"};
  for (size_t i = 0; i <= plan.size(); ++i)
    EXPECT_FALSE(patterns.dead_end(after(l.task, std::vector<std::string>(plan.begin(), plan.begin() + i)))) << i;
  EXPECT_TRUE(is_goal(l.task, after(l.task, plan)));
}

TEST(PatternDeadEnds, BestFirstSearchPrunesTheDeadEndsAndFindsAValidPlan) {
  testing::Loaded l = testing::load_text(kDomain, problem("f0"));
  FfHeuristic ff(l.task);
  PlannerOptions o;
  o.mode = SearchMode::BestFirst;
  PlannerResult r = plan_with_ff_strategy(l.task, ff, initial_state(l.task), o);
  ASSERT_EQ(r.result.status, SearchStatus::Solved);
  EXPECT_EQ(r.pattern_rounds, 1);
  EXPECT_GE(r.patterns.patterns_kept, 1);
  std::vector<PlanStep> steps;
  for (ActionId a : plan_without_auxiliary(l.task, r.result.plan)) {
    PlanStep s;
    s.action = l.task.schema_names[l.task.actions[a].schema];
    for (int o2 : l.task.actions[a].args) s.args.push_back(l.task.object_names[o2]);
    steps.push_back(std::move(s));
  }
  EXPECT_TRUE(validate_plan(l.domain, l.problem, steps).valid);
}

// Where nothing is a dead end (every move can be undone), no pattern is kept and the search is as before.
TEST(PatternDeadEnds, KeepNothingWhereThereAreNoDeadEnds) {
  const std::string domain =
      "(define (domain rooms) (:requirements :strips) (:predicates (at ?r) (in ?b ?r) (holding ?b) (free))"
      " (:action go :parameters (?a ?b) :precondition (at ?a) :effect (and (at ?b) (not (at ?a))))"
      " (:action pick :parameters (?b ?r) :precondition (and (at ?r) (in ?b ?r) (free))"
      "  :effect (and (holding ?b) (not (in ?b ?r)) (not (free))))"
      " (:action drop :parameters (?b ?r) :precondition (and (at ?r) (holding ?b))"
      "  :effect (and (in ?b ?r) (free) (not (holding ?b)))))";
  const std::string prob =
      "(define (problem two) (:domain rooms) (:objects r1 r2 b1 b2)"
      " (:init (at r1) (in b1 r1) (in b2 r1) (free)) (:goal (and (in b1 r2) (in b2 r2))))";
  testing::Loaded l = testing::load_text(domain, prob);
  PatternDeadEnds patterns(l.task, initial_state(l.task), Deadline());
  EXPECT_FALSE(patterns.start_dead());
  EXPECT_FALSE(patterns.active());
  EXPECT_GT(patterns.statistics().patterns_tried, 3);
  EXPECT_EQ(patterns.statistics().dead_abstract_states, 0);
}

}  // namespace
}  // namespace htamp::task
