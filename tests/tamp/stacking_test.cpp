// Stacking in HTAMP (tamp/stacking_symbols.h, tamp/stacking_rules.h): the symbols the tray/shelf scene gets
// (OnTop slot of B on A at A's tray slot, hand-over slots in the shared area, one zone), the symbols a
// clutter scene does not get, the stacking rules, and the two-box scene (B onto A) solved and judged by the
// MuJoCo physics.
#include <gtest/gtest.h>

#include <algorithm>

#include "../yumi_model.h"
#include "heuristic_at_start.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "sim/plan_runner.h"
#include "tamp/geometric_checker.h"
#include "tamp/htamp_planner.h"
#include "tamp/split_carries.h"
#include "tamp/stacking_symbols.h"
#include "tamp/task_geometry.h"
#include "task/goal_agenda.h"
#include "task/checked_heuristic.h"
#include "task/ff_heuristic.h"
#include "task/successor.h"

namespace htamp::tamp {
namespace {

using htamp::testing::yumi;

scene::Problem load(const std::string& relative) {
  return scene::load_problem_file(std::string(HTAMP_SOURCE_DIR) + "/" + relative);
}

const ObjectSymbols& symbols(const SymbolicTask& t, const std::string& name) {
  for (const ObjectSymbols& o : t.objects)
    if (o.name == name) return o;
  throw std::runtime_error("no object " + name);
}

int count_kind(const ObjectSymbols& o, Slot::Kind kind) {
  return static_cast<int>(std::count_if(o.slots.begin(), o.slots.end(), [&](const Slot& s) { return s.kind == kind; }));
}

SymbolicTask tray_shelf_task() {
  const scene::Problem p = load("domains/tray_shelf/tray_shelf.yaml");
  SymbolicOptions so;
  so.region_reach = goal_region_reach(p, yumi());
  return build_symbolic_task(p, arm_reach(p, yumi(), reasoning::MotionParams{}), so);
}

TEST(Stacking, TrayShelfGetsStackHandoverAndZoneSymbols) {
  const SymbolicTask t = tray_shelf_task();
  ASSERT_EQ(t.zones.size(), 1u);
  // B on A where A goes (its tray slot), placed by the left arm only (the right one does not reach the tray).
  const ObjectSymbols& b = symbols(t, "B");
  ASSERT_EQ(count_kind(b, Slot::Kind::OnTop), 1);
  const Slot& on_a = *std::find_if(b.slots.begin(), b.slots.end(), [](const Slot& s) { return s.kind == Slot::Kind::OnTop; });
  const ObjectSymbols& a = symbols(t, "A");
  EXPECT_EQ(a.name, t.objects[on_a.support].name);
  EXPECT_EQ(a.slots[on_a.support_slot].kind, Slot::Kind::Goal);
  EXPECT_FALSE(on_a.conf[0].empty());
  EXPECT_TRUE(on_a.conf[1].empty());
  // A, B and I change hands through the middle; C, D and H do not.
  for (const char* n : {"A", "B", "I"}) EXPECT_EQ(count_kind(symbols(t, n), Slot::Kind::Handover), 1) << n;
  for (const char* n : {"C", "D", "H"}) EXPECT_EQ(count_kind(symbols(t, n), Slot::Kind::Handover), 0) << n;
  // D starts in the zone, which is full.
  EXPECT_EQ(symbols(t, "D").slots[0].zone, 0);
  EXPECT_NE(t.problem_text.find("(zone-full " + t.zones[0] + ")"), std::string::npos);
  EXPECT_NE(t.problem_text.find("(on-surface b " + on_a.pos + ")"), std::string::npos);
  // The stack and unstack templates ground; A's tray slot is the left arm's only.
  bool stack = false, unstack = false;
  for (task::ActionId x = 0; x < t.task.num_actions(); ++x) {
    const std::string n = t.task.action_name(x);
    stack = stack || n.rfind("(stack larm b", 0) == 0;
    unstack = unstack || n.rfind("(unstack", 0) == 0;
  }
  EXPECT_TRUE(stack);
  EXPECT_TRUE(unstack);
  for (const Slot& s : a.slots)
    if (s.kind == Slot::Kind::Goal) {
      EXPECT_FALSE(s.conf[0].empty());
      EXPECT_TRUE(s.conf[1].empty());
    }
}

// The geometric heuristic on the tray/shelf start learns the paper's blockers: I in front of A, H in front
// of B (the right arm's configurations for them).
TEST(Stacking, TrayShelfHeuristicLearnsThatIAndHBlockAAndB) {
  const scene::Problem p = load("domains/tray_shelf/tray_shelf.yaml");
  SymbolicOptions so;
  so.region_reach = goal_region_reach(p, yumi());
  const std::vector<std::string> learned = testing::learned_at_start(p, so).facts;
  EXPECT_NE(std::find(learned.begin(), learned.end(), "(iscrit i q-a-r)"), learned.end());
  EXPECT_NE(std::find(learned.begin(), learned.end(), "(iscrit h q-b-r)"), learned.end());
}

task::ActionId action_named(const task::Task& t, const std::string& name) {
  for (task::ActionId x = 0; x < t.num_actions(); ++x)
    if (t.action_name(x) == name) return x;
  throw std::runtime_error("no action " + name);
}

// B on A needs A in the tray (every stack of B has A at its tray slot as a precondition): the goal layers
// put B's goal after A's, with I and C; the climbs then carry nothing towards B before A is in place.
TEST(Stacking, TrayShelfGoalLayersPutBOnAAfterTheOthers) {
  const SymbolicTask t = tray_shelf_task();
  const std::vector<std::vector<task::FactId>> layers = task::compute_goal_layers(t.task);
  ASSERT_EQ(layers.size(), 2u);
  std::vector<std::string> first, second;
  for (task::FactId f : layers[0]) first.push_back(t.task.fact_name(f));
  for (task::FactId f : layers[1]) second.push_back(t.task.fact_name(f));
  EXPECT_EQ(first.size(), 3u) << ::testing::PrintToString(first);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].rfind("(on-surface b ", 0), 0u) << second[0];
  // A problem whose goals need nothing of each other keeps one entry.
  scene::ClutterParams cp;
  cp.objects = 15;
  cp.seed = 1;
  const scene::Problem clutter = scene::generate_clutter(cp).problem;
  const SymbolicTask c = build_symbolic_task(clutter, arm_reach(clutter, yumi(), reasoning::MotionParams{}), SymbolicOptions{});
  EXPECT_EQ(task::compute_goal_layers(c.task).size(), 1u);
}

// An arm may not wait at the hand-over spot for an object that is not there yet (it would stand in the
// way of the arm bringing it): Move to a configuration applies only where its object stands.
TEST(Stacking, AnArmMovesOnlyToWhereItsObjectStands) {
  const SymbolicTask t = tray_shelf_task();
  const task::State start = task::initial_state(t.task);
  EXPECT_TRUE(task::is_applicable(t.task, start, action_named(t.task, "(move rarm home-r q-i-r)")));
  EXPECT_FALSE(task::is_applicable(t.task, start, action_named(t.task, "(move larm home-l q-i-h4-l)")));
}

// A carry split by a wait (I carried to an away slot and held there while the left arm takes D out of the
// middle, then on to the middle) becomes one carry after the left arm's actions.
TEST(Stacking, ASplitCarryIsMerged) {
  const SymbolicTask t = tray_shelf_task();
  const TaskGeometry g(t);
  const task::State start = task::initial_state(t.task);
  std::vector<task::ActionId> plan;
  for (const char* n : {"(move rarm home-r q-i-r)", "(pickup rarm i q-i-r p-i)", "(moveholding rarm i q-i-r q-i-a1-r p-i p-i-a1)",
                        "(move larm home-l q-d-l)", "(pickup larm d q-d-l p-d)", "(moveholding larm d q-d-l q-d-a1-l p-d p-d-a1)",
                        "(putdown larm d q-d-a1-l home-l p-d-a1)", "(moveholding rarm i q-i-a1-r q-i-h4-r p-i-a1 p-i-h4)",
                        "(putdown rarm i q-i-h4-r home-r p-i-h4)"})
    plan.push_back(action_named(t.task, n));
  const std::vector<task::ActionId> merged = merge_split_carries(g, start, plan);
  std::vector<std::string> names;
  for (task::ActionId a : merged) names.push_back(t.task.action_name(a));
  const std::vector<std::string> expected{"(move rarm home-r q-i-r)", "(pickup rarm i q-i-r p-i)", "(move larm home-l q-d-l)",
                                          "(pickup larm d q-d-l p-d)", "(moveholding larm d q-d-l q-d-a1-l p-d p-d-a1)",
                                          "(putdown larm d q-d-a1-l home-l p-d-a1)", "(moveholding rarm i q-i-r q-i-h4-r p-i p-i-h4)",
                                          "(putdown rarm i q-i-h4-r home-r p-i-h4)"};
  EXPECT_EQ(names, expected);
  // Nothing to merge: the plan comes back as it was.
  EXPECT_EQ(merge_split_carries(g, start, merged), merged);
}

TEST(Stacking, ClutterGetsNoStackingSymbols) {
  scene::ClutterParams cp;
  cp.objects = 15;
  cp.seed = 2;
  const scene::ClutterScene cs = scene::generate_clutter(cp);
  const SymbolicTask t = build_symbolic_task(cs.problem, arm_reach(cs.problem, yumi(), reasoning::MotionParams{}), SymbolicOptions{});
  EXPECT_TRUE(t.zones.empty());
  for (const char* word : {"stack", "zone", "covered"}) EXPECT_EQ(t.problem_text.find(word), std::string::npos) << word;
  for (task::ActionId x = 0; x < t.task.num_actions(); ++x) {
    const std::string n = t.task.action_name(x);
    EXPECT_EQ(n.find("stack"), std::string::npos) << n;
  }
  for (task::FactId f = 0; f < t.task.num_facts(); ++f) {
    const std::string n = t.task.fact_name(f);
    EXPECT_EQ(n.find("zone"), std::string::npos) << n;
    EXPECT_EQ(n.find("covered"), std::string::npos) << n;
  }
}

TEST(Stacking, RulesForbidBigOnSmallAndStackingInTheMiddle) {
  scene::Problem p = load("domains/tray_shelf/tray_shelf.yaml");
  const auto reaches = arm_reach(p, yumi(), reasoning::MotionParams{});
  scene::Literal a_on_b;
  a_on_b.predicate = scene::Literal::Predicate::On;
  a_on_b.args = {"A", "B"};
  p.goal = {a_on_b};
  EXPECT_THROW(build_symbolic_task(p, reaches, SymbolicOptions{}), InputError);
  // D stands in the middle region, which forbids stacking.
  scene::Literal b_on_d = a_on_b;
  b_on_d.args = {"B", "D"};
  p.goal = {b_on_d};
  EXPECT_THROW(build_symbolic_task(p, reaches, SymbolicOptions{}), InputError);
}

TEST(Stacking, TwoBoxesBOntoAHoldsInPhysics) {
  const scene::Problem p = load("domains/stacking/two_boxes.yaml");
  HtampOptions o;
  o.seed = 1;
  o.timeout = 30;
  const HtampResult r = solve_htamp(p, yumi(), o);
  ASSERT_EQ(r.status, HtampResult::Status::Solved) << r.message;
  ASSERT_EQ(r.plan.size(), 4u);
  EXPECT_EQ(r.plan[3].rfind("(stack ", 0), 0u) << r.plan[3];
  sim::PlanRunner runner(p, sim::RunOptions{});
  const sim::Verdict v = runner.run(r.hybrid, "plan.json");
  ASSERT_EQ(v.literals.size(), 1u);
  EXPECT_TRUE(v.literals[0].holds) << v.literals[0].reason;
  EXPECT_TRUE(v.success()) << sim::verdict_to_json(v);
}

}  // namespace
}  // namespace htamp::tamp
