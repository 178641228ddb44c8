// Alg. 1 (tamp/relaxed_geometric_reasoning.h) through the heuristic that runs it (Alg. 2): a goal region
// with no room for the object gives Infeas(Pos, o); a goal region with room that no arm can carry the
// object to gives UnReach(arm, Q). And the slot table (tamp/hybrid_context.h): an OnTop slot follows its
// bottom, and every other object's slots are occupants of a placement request.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../yumi_model.h"
#include "heuristic_at_start.h"
#include "scene/problem_yaml.h"
#include "script/pick_place.h"
#include "tamp/htamp_planner.h"

namespace htamp::tamp {
namespace {

using htamp::testing::yumi;

using testing::learned_at_start;

// A learned fact that starts with `prefix` and names `symbol`.
bool learned(const std::vector<std::string>& facts, const std::string& prefix, const std::string& symbol) {
  return std::any_of(facts.begin(), facts.end(), [&](const std::string& f) {
    return f.rfind(prefix, 0) == 0 && f.find(symbol) != std::string::npos;
  });
}

TEST(RelaxedGeometricReasoning, AGoalRegionWithoutRoomIsInfeas) {
  script::PickPlaceScene s = script::make_pick_place_scene(1);
  s.problem.regions.front().size = Eigen::Vector2d(0.01, 0.01);  // smaller than the object's footprint
  const testing::LearnedAtStart l = learned_at_start(s.problem);
  // Infeas of a's goal position; no arm is blamed for the goal (q-a-g*: a's grasps there).
  EXPECT_TRUE(learned(l.facts, "(infeas ", "p-a-g")) << ::testing::PrintToString(l.facts);
  EXPECT_FALSE(learned(l.facts, "(unreach ", "q-a-g")) << ::testing::PrintToString(l.facts);
  EXPECT_GT(l.stats.infeas, 0);
}

TEST(RelaxedGeometricReasoning, AGoalRegionNoArmCanCarryToIsUnReach) {
  script::PickPlaceScene s = script::make_pick_place_scene(1);
  scene::Region& goal = s.problem.regions.front();
  goal.pose.translation().x() = 0.74;  // room enough, beyond the arms' reach
  goal.pose.translation().y() = 0.45;
  goal.size = Eigen::Vector2d(0.12, 0.12);
  const testing::LearnedAtStart l = learned_at_start(s.problem);
  // UnReach of the carrying arm's grasp at the goal position; the position itself is not infeasible.
  EXPECT_TRUE(learned(l.facts, "(unreach ", "q-a-g")) << ::testing::PrintToString(l.facts);
  EXPECT_FALSE(learned(l.facts, "(infeas ", "p-a-g")) << ::testing::PrintToString(l.facts);
  EXPECT_GT(l.stats.unreach, 0);
}

TEST(SlotTable, AnOnTopSlotFollowsItsBottomAndOtherSlotsAreOccupants) {
  const scene::Problem p = scene::load_problem_file(std::string(HTAMP_SOURCE_DIR) + "/domains/stacking/two_boxes.yaml");
  const SymbolicTask sym = build_symbolic_task(p, arm_reach(p, yumi(), reasoning::MotionParams{}), SymbolicOptions{});
  const TaskGeometry g(sym);
  SlotTable slots(g, p, SlotParams{});
  const int a = 0, b = 1;
  ASSERT_EQ(sym.objects[a].name, "A");
  ASSERT_EQ(sym.objects[b].name, "B");
  int on_top = -1;
  for (size_t k = 0; k < sym.objects[b].slots.size(); ++k)
    if (sym.objects[b].slots[k].kind == Slot::Kind::OnTop) on_top = static_cast<int>(k);
  ASSERT_GE(on_top, 0);
  const Slot& top = sym.objects[b].slots[on_top];
  ASSERT_EQ(top.support, a);
  // The initial slots hold the start poses.
  EXPECT_TRUE(slots.pose(a, 0)->isApprox(p.movable[a].pose));
  // B placed on A where A stands now, then A's slot moves by 5 cm: B's slot moves with it.
  Pose on_a = *slots.pose(a, top.support_slot);
  on_a.translation().z() += 0.5 * (p.movable[a].height() + p.movable[b].height());
  slots.assign(b, on_top, on_a);
  EXPECT_TRUE(slots.pose(b, on_top)->isApprox(on_a));
  Pose moved = *slots.pose(a, top.support_slot);
  moved.translation().x() += 0.05;
  slots.assign(a, top.support_slot, moved);
  EXPECT_NEAR(slots.pose(b, on_top)->translation().x(), on_a.translation().x() + 0.05, 1e-12);
  slots.forget(a, top.support_slot);
  EXPECT_FALSE(slots.pose(b, on_top).has_value());  // no bottom pose, no top pose
  // A placement request for one of A's slots other than its start lists B's start as an occupant.
  int a_other = -1;
  for (size_t k = 1; k < sym.objects[a].slots.size(); ++k) a_other = static_cast<int>(k);
  ASSERT_GT(a_other, 0);
  const reasoning::PlacementRequest r = slots.request(a, a_other, 1, 7);
  EXPECT_TRUE(std::any_of(r.occupied.begin(), r.occupied.end(),
                          [&](const auto& o) { return o.name == p.movable[b].name; }));
}

}  // namespace
}  // namespace htamp::tamp
