// h_FF on hand-checked states: values, helpful actions and relaxed plan layers.
#include <gtest/gtest.h>

#include "task/ff_heuristic.h"
#include "task/successor.h"
#include "test_support.h"

namespace htamp::task {
namespace {

using testing::action;
using testing::data_file;
using testing::load;
using testing::names;

using Names = std::vector<std::string>;

TEST(FfHeuristic, SussmanAnomaly) {
  // c on a, a and b on the table; goal a on b on c. Relaxed plan (by level):
  //   0: pick-up b, unstack c a   1: stack b c, pick-up a   2: stack a b      => h = 5
  Task t = load(data_file("blocks-domain.pddl"), data_file("blocks-3.pddl")).task;
  FfHeuristic ff(t);
  Evaluation e = ff.evaluate(initial_state(t));
  ASSERT_FALSE(e.dead_end);
  EXPECT_EQ(e.h, 5);
  ASSERT_EQ(e.relaxed_plan.layers.size(), 3u);
  EXPECT_EQ(names(t, e.relaxed_plan.layers[0]), (Names{"(pick-up b)", "(unstack c a)"}));
  EXPECT_EQ(names(t, e.relaxed_plan.layers[1]), (Names{"(pick-up a)", "(stack b c)"}));
  EXPECT_EQ(names(t, e.relaxed_plan.layers[2]), (Names{"(stack a b)"}));
  // Helpful: applicable actions adding a level-1 subgoal (holding b, clear a).
  EXPECT_EQ(names(t, e.helpful_actions), (Names{"(pick-up b)", "(unstack c a)"}));
  EXPECT_EQ(e.relaxed_plan.size(), e.h);
}

TEST(FfHeuristic, SussmanAfterUnstackingC) {
  // All three blocks on the table: pick-up a, pick-up b at level 0, stack a b, stack b c at level 1.
  Task t = load(data_file("blocks-domain.pddl"), data_file("blocks-3.pddl")).task;
  FfHeuristic ff(t);
  State s = apply(t, initial_state(t), action(t, "(unstack c a)"));
  s = apply(t, s, action(t, "(put-down c)"));
  Evaluation e = ff.evaluate(s);
  EXPECT_EQ(e.h, 4);
  EXPECT_EQ(names(t, e.helpful_actions), (Names{"(pick-up a)", "(pick-up b)"}));
}

TEST(FfHeuristic, GripperUsesOneGripperPerBallAndOneMove) {
  // Four balls in room a: one move and, per ball, one pick and one drop: h = 9. Ties between the
  // two grippers go to the first achiever (left).
  Task t = load(data_file("gripper-domain.pddl"), data_file("gripper-4.pddl")).task;
  FfHeuristic ff(t);
  Evaluation e = ff.evaluate(initial_state(t));
  EXPECT_EQ(e.h, 9);
  EXPECT_EQ(names(t, e.helpful_actions), (Names{"(move rooma roomb)", "(pick ball1 rooma left)", "(pick ball2 rooma left)",
                                                "(pick ball3 rooma left)", "(pick ball4 rooma left)"}));
}

TEST(FfHeuristic, GoalStateHasZeroAndNoHelpfulActions) {
  Task t = load(data_file("blocks-domain.pddl"), data_file("blocks-3.pddl")).task;
  FfHeuristic ff(t);
  State s = initial_state(t);
  for (const char* a : {"(unstack c a)", "(put-down c)", "(pick-up b)", "(stack b c)", "(pick-up a)", "(stack a b)"})
    s = apply(t, s, action(t, a));
  ASSERT_TRUE(is_goal(t, s));
  Evaluation e = ff.evaluate(s);
  EXPECT_EQ(e.h, 0);
  EXPECT_TRUE(e.helpful_actions.empty());
  EXPECT_TRUE(e.relaxed_plan.layers.empty());
}

TEST(FfHeuristic, ConditionalEffectsAndNegativePreconditions) {
  // In the hall: flip main (lights l1), walk to the kitchen; the kitchen bulb b1 is broken: repair
  // it (needs s1 off), flip s1 (lights b1 since it is no longer broken), walk back to the hall:
  // relaxed plan of 5 actions, over 4 levels (b1 on needs not-broken b1, reached at level 2).
  Task t = load(data_file("adl-domain.pddl"), data_file("adl-problem.pddl")).task;
  FfHeuristic ff(t);
  Evaluation e = ff.evaluate(initial_state(t));
  EXPECT_EQ(e.h, 5);
  ASSERT_EQ(e.relaxed_plan.layers.size(), 3u);
  EXPECT_EQ(names(t, e.relaxed_plan.layers[0]), (Names{"(walk hall kitchen)", "(flip main hall)"}));
  EXPECT_EQ(names(t, e.relaxed_plan.layers[1]), (Names{"(walk kitchen hall)", "(repair b1 kitchen)"}));
  EXPECT_EQ(names(t, e.relaxed_plan.layers[2]), (Names{"(flip s1 kitchen)"}));
  EXPECT_EQ(names(t, e.helpful_actions), (Names{"(walk hall kitchen)", "(flip main hall)"}));
}

TEST(FfHeuristic, RelaxedDeadEnd) {
  // b1 lies in roomc, which is no room: nothing can pick it up.
  testing::Loaded l = testing::load_text(
      "(define (domain g) (:predicates (room ?r) (at-robby ?r) (at ?b ?r) (carry ?b))"
      " (:action move :parameters (?from ?to) :precondition (and (room ?to) (at-robby ?from))"
      "  :effect (and (at-robby ?to) (not (at-robby ?from))))"
      " (:action pick :parameters (?b ?r) :precondition (and (room ?r) (at ?b ?r) (at-robby ?r))"
      "  :effect (and (carry ?b) (not (at ?b ?r)))))",
      "(define (problem p) (:domain g) (:objects ra rc b1) (:init (room ra) (at-robby ra) (at b1 rc)) (:goal (carry b1)))");
  FfHeuristic ff(l.task);
  EXPECT_TRUE(ff.evaluate(initial_state(l.task)).dead_end);
}

TEST(FfHeuristic, AddingAFactAndRecomputing) {
  // The extension point HTAMP uses: add an atom to a state and evaluate again (here a is put into
  // the hand: it no longer has to be picked up, h = stack a b, pick-up b, stack b c = 3).
  Task t = load(data_file("blocks-domain.pddl"), data_file("blocks-3.pddl")).task;
  FfHeuristic ff(t);
  State s = initial_state(t);
  int before = ff.evaluate(s).h;
  set_fact(t, s, testing::fact(t, "holding", {"a"}), true);  // pretend a is in the hand
  int after = ff.evaluate(s).h;
  EXPECT_EQ(before, 5);
  EXPECT_EQ(after, 3);
  EXPECT_EQ(ff.evaluate_towards(initial_state(t), {testing::fact(t, "on", {"b", "c"})}).h, 2);
}

}  // namespace
}  // namespace htamp::task
