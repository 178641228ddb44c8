// Loops cut from plans (task/plan_loops.h): a stretch back to a state visited before goes, the rest stays
// applicable and reaches the same goal.
#include <gtest/gtest.h>

#include "task/plan_loops.h"
#include "task/successor.h"
#include "test_support.h"

namespace htamp::task {
namespace {

std::vector<ActionId> actions(const Task& task, const std::vector<std::string>& names) {
  std::vector<ActionId> out;
  for (const std::string& n : names) out.push_back(testing::action(task, n));
  return out;
}

const std::vector<std::string> kSussman = {"(unstack c a)", "(put-down c)", "(pick-up b)",
                                           "(stack b c)",   "(pick-up a)",  "(stack a b)"};

TEST(PlanLoops, APlanWithoutLoopsStaysAsItIs) {
  const testing::Loaded l = testing::load(testing::data_file("blocks-domain.pddl"), testing::data_file("blocks-3.pddl"));
  const std::vector<ActionId> plan = actions(l.task, kSussman);
  EXPECT_EQ(without_loops(l.task, initial_state(l.task), plan), plan);
}

TEST(PlanLoops, AStepThereAndBackAndALongerLoopAreCut) {
  const testing::Loaded l = testing::load(testing::data_file("blocks-domain.pddl"), testing::data_file("blocks-3.pddl"));
  std::vector<std::string> looped = {"(pick-up b)", "(put-down b)",                                  // there and back
                                     "(unstack c a)", "(put-down c)", "(pick-up c)", "(stack c a)"};  // back to the start
  looped.insert(looped.end(), kSussman.begin(), kSussman.end());
  looped.insert(looped.begin() + 10, {"(pick-up a)", "(put-down a)"});  // inside the plan, after (stack b c)
  const std::vector<ActionId> cut = without_loops(l.task, initial_state(l.task), actions(l.task, looped));
  EXPECT_EQ(testing::names(l.task, cut), testing::names(l.task, actions(l.task, kSussman)));
  State s = initial_state(l.task);
  for (ActionId a : cut) {
    ASSERT_TRUE(is_applicable(l.task, s, a));
    s = apply(l.task, s, a);
  }
  EXPECT_TRUE(is_goal(l.task, s));
}

}  // namespace
}  // namespace htamp::task
