// The tabletop domain of the paper (section 4.2) parses and grounds with its dynamic predicates, and
// the HTAMP hooks work on it: atoms added to a state, a checked relaxed plan (Algorithm 2), a refused
// transition that teaches an atom (Algorithm 3).
#include <gtest/gtest.h>

#include <algorithm>

#include "task/checked_heuristic.h"
#include "task/ff_heuristic.h"
#include "task/ff_planner.h"
#include "task/successor.h"
#include "test_support.h"

namespace htamp::task {
namespace {

const std::set<std::string> kDynamic = {"iscrit", "unreach", "infeas"};

testing::Loaded tabletop() {
  std::string dir = HTAMP_TABLETOP_DIR;
  return testing::load(dir + "/domain.pddl", dir + "/problem-two-objects.pddl", kDynamic);
}

bool contains(const std::vector<std::string>& plan, const std::string& prefix) {
  return std::any_of(plan.begin(), plan.end(), [&](const std::string& s) { return s.rfind(prefix, 0) == 0; });
}

TEST(Tabletop, ParsesAndGroundsWithTheDynamicPredicates) {
  testing::Loaded l = tabletop();
  const Task& t = l.task;
  EXPECT_EQ(l.domain.actions.size(), 6u);
  EXPECT_GT(t.num_actions(), 0);
  // Move of the left arm to qa needs "not (iscrit o qa)" for both objects and "not (unreach larm qa)".
  ActionId move = testing::action(t, "(move larm home-l qa)");
  auto has_pre = [&](const std::string& name) {
    for (FactId f : t.actions[move].pre)
      if (t.fact_name(f) == name) return true;
    return false;
  };
  EXPECT_TRUE(has_pre("(not-iscrit a qa)"));
  EXPECT_TRUE(has_pre("(not-iscrit b qa)"));
  EXPECT_TRUE(has_pre("(not-unreach larm qa)"));
  // The right arm reaches only right configurations.
  EXPECT_THROW(testing::action(t, "(move rarm home-r qa)"), std::runtime_error);
  EXPECT_NO_THROW(testing::action(t, "(move rarm home-r qr)"));
  // Infeas is kept in MoveHolding.
  auto infeas = t.find_fact("infeas", {"pgoal", "a"});
  ASSERT_TRUE(infeas);
  EXPECT_TRUE(t.facts[*infeas].dynamic);
}

TEST(Tabletop, WithoutDynamicMarkingTheGeometricLiteralsAreCompiledAway) {
  std::string dir = HTAMP_TABLETOP_DIR;
  Task t = testing::load(dir + "/domain.pddl", dir + "/problem-two-objects.pddl").task;
  EXPECT_FALSE(t.find_fact("unreach", {"larm", "qa"}));
  EXPECT_FALSE(t.find_fact("iscrit", {"b", "qa"}));
}

TEST(Tabletop, CriticalObjectRaisesTheHeuristicAsInExample1) {
  // h(init) = 4 (Move, PickUp, MoveHolding, PutDown of a); with b critical for qa, b must be picked
  // up and put down first (in the relaxation, anywhere): 7.
  testing::Loaded l = tabletop();
  const Task& t = l.task;
  FfHeuristic ff(t);
  State s = initial_state(t);
  EXPECT_EQ(ff.evaluate(s).h, 4);
  set_fact(t, s, testing::fact(t, "iscrit", {"b", "qa"}), true);
  Evaluation e = ff.evaluate(s);
  EXPECT_EQ(e.h, 7);
  std::vector<std::string> first_layer = testing::names(t, e.relaxed_plan.layers[0]);
  EXPECT_TRUE(contains(first_layer, "(move larm home-l qb)"));
}

// Stand-in geometry: b, as long as it stands at pb, blocks the way to qa.
struct Geometry {
  explicit Geometry(const Task& t)
      : task(t), crit(testing::fact(t, "iscrit", {"b", "qa"})), b_at_pb(testing::fact(t, "on-surface", {"b", "pb", "qb"})) {}
  bool goes_to_qa(ActionId a) const {
    const std::string n = task.action_name(a);
    return (n.rfind("(move ", 0) == 0 || n.rfind("(moveholding ", 0) == 0) && n.find(" qa ") != std::string::npos;
  }
  const Task& task;
  FactId crit, b_at_pb;
};

// Relaxed geometric reasoning: a relaxed plan going to qa while b stands at pb is refused with
// iscrit(b, qa), unless that is already known.
class BlocksGraspOfA : public RelaxedPlanChecker {
 public:
  explicit BlocksGraspOfA(const Task& t) : g_(t) {}
  RelaxedPlanCheck check(const State& s, const Evaluation& e) override {
    ++calls;
    if (!s.test(g_.b_at_pb) || s.test(g_.crit)) return {};
    for (const auto& layer : e.relaxed_plan.layers)
      for (ActionId a : layer)
        if (g_.goes_to_qa(a)) return RelaxedPlanCheck{false, {g_.crit}};
    return {};
  }
  int calls = 0;

 private:
  Geometry g_;
};

TEST(Tabletop, CheckedRelaxedPlanHeuristicLearnsTheCriticalObject) {
  testing::Loaded l = tabletop();
  const Task& t = l.task;
  FfHeuristic ff(t);
  BlocksGraspOfA checker(t);
  CheckedRelaxedPlanHeuristic h(t, ff, checker, 5);
  Evaluation e = h.evaluate(initial_state(t));
  EXPECT_EQ(e.h, 7);
  EXPECT_EQ(e.learned_facts, std::vector<FactId>{testing::fact(t, "iscrit", {"b", "qa"})});
  EXPECT_EQ(checker.calls, 2);

  // The search keeps the learned atom in its states: the plan takes b away before grasping a (and,
  // symbolically, may put b anywhere: on the table elsewhere, or on a and later off it again).
  PlannerResult r = plan_with_ff_strategy(t, h, initial_state(t), PlannerOptions{});
  ASSERT_EQ(r.result.status, SearchStatus::Solved);
  std::vector<std::string> plan = testing::names(t, r.result.plan);
  std::string text;
  for (const auto& p : plan) text += p + " ";
  auto move_b = std::find_if(plan.begin(), plan.end(), [](const std::string& s) { return s.rfind("(pickup larm b", 0) == 0; });
  auto move_a = std::find(plan.begin(), plan.end(), "(pickup larm a qa pa)");
  EXPECT_LT(move_b, move_a) << text;
}

// Stand-in motion planner: going to qa fails while b stands at pb, reporting b as the collision.
class MotionBlockedByB : public TransitionValidator {
 public:
  explicit MotionBlockedByB(const Task& t) : g_(t) {}
  TransitionCheck check(const State& from, ActionId a, const State&) override {
    if (g_.goes_to_qa(a) && from.test(g_.b_at_pb)) {
      ++failures;
      return TransitionCheck{false, {g_.crit}};
    }
    return {};
  }
  int failures = 0;

 private:
  Geometry g_;
};

TEST(Tabletop, MotionFailureAddsTheAtomAndTheSearchResumes) {
  testing::Loaded l = tabletop();
  const Task& t = l.task;
  for (SearchMode mode : {SearchMode::EnforcedHillClimbing, SearchMode::BestFirst}) {
    FfHeuristic ff(t);
    MotionBlockedByB motion(t);
    PlannerOptions o;
    o.mode = mode;
    o.validator = &motion;
    PlannerResult r = plan_with_ff_strategy(t, ff, initial_state(t), o);
    ASSERT_EQ(r.result.status, SearchStatus::Solved);
    EXPECT_GE(motion.failures, 1);
    std::vector<std::string> plan = testing::names(t, r.result.plan);
    std::string text;
    for (const auto& p : plan) text += p + " ";
    EXPECT_TRUE(contains(plan, "(putdown larm b") || contains(plan, "(stack larm b")) << "b must be moved out of the way: " << text;
    EXPECT_TRUE(is_goal(t, r.result.end_state));
    EXPECT_FALSE(r.result.end_state.test(testing::fact(t, "on-surface", {"b", "pb", "qb"})));
  }
}

}  // namespace
}  // namespace htamp::task
