// The plan validator, on the lifted PDDL: accepts valid plans, pinpoints the first bad step.
#include <gtest/gtest.h>

#include "core/error.h"
#include "pddl/parser.h"
#include "task/plan_validator.h"
#include "test_support.h"

namespace htamp::task {
namespace {

struct Fixture {
  pddl::Domain domain = pddl::read_domain_file(testing::data_file("blocks-domain.pddl"));
  pddl::Problem problem = pddl::read_problem_file(testing::data_file("blocks-3.pddl"), domain);
  PlanValidation check(const std::string& plan) { return validate_plan(domain, problem, parse_plan(plan, "plan.txt")); }
};

TEST(PlanValidator, AcceptsTheSussmanPlan) {
  Fixture f;
  PlanValidation v = f.check("(unstack c a)\n(put-down c)\n(pick-up b)\n(stack b c)\n(pick-up a)\n(stack a b)\n; cost = 6\n");
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_EQ(v.message, "plan valid, 6 steps");
}

TEST(PlanValidator, FirstUnsatisfiedPrecondition) {
  Fixture f;
  PlanValidation v = f.check("(pick-up a)\n");
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, 0);
  EXPECT_EQ(v.message, "step 1 (pick-up a): precondition does not hold");
}

TEST(PlanValidator, GoalNotReached) {
  Fixture f;
  PlanValidation v = f.check("(unstack c a)\n(put-down c)\n");
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, -1);
  EXPECT_NE(v.message.find("the goal does not hold"), std::string::npos);
}

TEST(PlanValidator, UnknownActionObjectAndArity) {
  Fixture f;
  EXPECT_EQ(f.check("(fly a)").message, "step 1 (fly a): unknown action");
  EXPECT_EQ(f.check("(pick-up z)").message, "step 1 (pick-up z): unknown object 'z'");
  EXPECT_EQ(f.check("(stack a)").message, "step 1 (stack a): expected 2 arguments");
}

TEST(PlanValidator, ParameterTypesAreChecked) {
  pddl::Domain d = pddl::parse_domain(
      "(define (domain t) (:types x y) (:predicates (p ?a - x)) (:action a :parameters (?a - x) :effect (p ?a)))", "d");
  pddl::Problem p = pddl::parse_problem("(define (problem q) (:domain t) (:objects o - y) (:goal (p o)))", "p", d);
  PlanValidation v = validate_plan(d, p, parse_plan("(a o)", "plan"));
  EXPECT_EQ(v.message, "step 1 (a o): object 'o' does not have the type of ?a");
}

TEST(PlanValidator, ConditionalEffectsReadTheOldState) {
  pddl::Domain d = pddl::read_domain_file(testing::data_file("adl-domain.pddl"));
  pddl::Problem p = pddl::read_problem_file(testing::data_file("adl-problem.pddl"), d);
  // Flipping main twice turns l1 on and then off again.
  std::string plan = "(flip main hall)\n(walk hall kitchen)\n(repair b1 kitchen)\n(flip s1 kitchen)\n(walk kitchen hall)\n";
  EXPECT_TRUE(validate_plan(d, p, parse_plan(plan, "plan")).valid);
  PlanValidation twice = validate_plan(d, p, parse_plan("(flip main hall)\n(flip main hall)\n" + plan.substr(17), "plan"));
  EXPECT_FALSE(twice.valid);
  EXPECT_NE(twice.message.find("goal"), std::string::npos);
}

TEST(PlanValidator, MalformedPlanText) {
  EXPECT_THROW(parse_plan("(pick-up a", "plan.txt"), InputError);
  EXPECT_THROW(parse_plan("pick-up a", "plan.txt"), InputError);
  EXPECT_THROW(parse_plan("((pick-up) a)", "plan.txt"), InputError);
  EXPECT_TRUE(parse_plan("; nothing\n", "plan.txt").empty());
}

}  // namespace
}  // namespace htamp::task
