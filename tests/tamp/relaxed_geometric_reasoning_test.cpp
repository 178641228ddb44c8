// Alg. 1 (tamp/relaxed_geometric_reasoning.h) through the heuristic that runs it (Alg. 2): a goal region
// with no room for the object gives Infeas(Pos, o); a goal region with room that no arm can carry the
// object to gives UnReach(arm, Q). And the slot table (tamp/hybrid_context.h): an OnTop slot follows its
// bottom, every other object's slots are occupants of a placement request, and a slot in a packed region
// (the tray) stands in the middle across it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../yumi_model.h"
#include "geometry/ik.h"
#include "heuristic_at_start.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "script/pick_place.h"
#include "tamp/htamp_planner.h"
#include "tamp/stacking_symbols.h"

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

// The other arm waiting over the goal region blocks every way there only until it moves: the relaxed plan
// may send it home first (as for a reach, Alg. 1 line 5), so nothing about the goal is learned from it.
TEST(RelaxedGeometricReasoning, TheOtherArmWaitingOverTheGoalIsNotLearned) {
  script::PickPlaceScene s = script::make_pick_place_scene(1);
  scene::Region& goal = s.problem.regions.front();
  goal.size = Eigen::Vector2d(0.06, 0.06);
  const testing::LearnedAtStart free = learned_at_start(s.problem);
  ASSERT_FALSE(learned(free.facts, "(infeas ", "p-a-g") || learned(free.facts, "(unreach ", "q-a-g"))
      << ::testing::PrintToString(free.facts);
  // The left hand down over the goal's centre, its fingertips 2 cm above the table.
  geometry::IkRequest req;
  req.target.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  req.target.translation() = goal.pose.translation() + Eigen::Vector3d(0, 0, 0.02);
  const geometry::IkResult ik = geometry::IkSolver(yumi(), geometry::Arm::Left).solve(req);
  ASSERT_TRUE(ik.ok());
  for (int k = 0; k < 7; ++k) s.problem.start.left[k] = ik.solutions.front()[k];
  const testing::LearnedAtStart l = learned_at_start(s.problem);
  EXPECT_FALSE(learned(l.facts, "(infeas ", "p-a-g")) << ::testing::PrintToString(l.facts);
  EXPECT_FALSE(learned(l.facts, "(unreach ", "q-a-g")) << ::testing::PrintToString(l.facts);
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

// The tray holds two objects side by side along its long side (y); across it (x) A's footprint leaves
// 8 mm to each wall. Sampled anywhere, A could stand a fraction of a millimetre from a wall, where the
// millimetres physics adds to a hand-over tip it onto the wall: every sample keeps nearly all 8 mm, and
// kPackedWallMargin from the tray's end.
TEST(SlotTable, APackedSlotStandsInTheMiddleAcrossTheTray) {
  const scene::Problem p = scene::load_problem_file(std::string(HTAMP_SOURCE_DIR) + "/domains/tray_shelf/tray_shelf.yaml");
  SymbolicOptions so;
  so.region_reach = goal_region_reach(p, yumi());
  const SymbolicTask sym = build_symbolic_task(p, arm_reach(p, yumi(), reasoning::MotionParams{}), so);
  const TaskGeometry g(sym);
  SlotTable slots(g, p, SlotParams{});
  const scene::Region& tray = *p.find_region("tray");
  const scene::MovableObject& box = *p.find_movable("A");
  const int a = static_cast<int>(&box - p.movable.data());
  int goal = -1;
  for (size_t k = 0; k < sym.objects[a].slots.size(); ++k)
    if (sym.objects[a].slots[k].kind == Slot::Kind::Goal && sym.objects[a].slots[k].region == "tray") goal = static_cast<int>(k);
  ASSERT_GE(goal, 0);
  const double wall_room = 0.5 * (tray.size.x() - box.size.x());  // 8 mm
  int sampled = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const reasoning::PlacementRequest r = slots.request(a, goal, 0, seed);
    const reasoning::PlacementResult at = reasoning::sample_placement(box, box.pose, r);
    if (!at.ok) continue;
    ++sampled;
    const Eigen::Vector3d local = tray.pose.inverse() * at.pose.translation();
    EXPECT_TRUE(scene::footprint_inside(scene::solid_at(box, at.pose), tray.pose, tray.size, 1e-9));
    EXPECT_GE(wall_room - std::abs(local.x()), wall_room - kPackedPlay - 1e-9) << "seed " << seed;
    EXPECT_LE(std::abs(local.x()), kPackedPlay + 1e-9) << "seed " << seed;
    // Along the tray, the footprint keeps its margin from the end wall of its cell.
    EXPECT_LE(std::abs(local.y()) + 0.5 * box.size.y(), 0.5 * tray.size.y() - kPackedWallMargin + 1e-9) << "seed " << seed;
  }
  EXPECT_EQ(sampled, 20);
}

// Tight places: an away slot's request at the tight gap with the keep-out around the held-goal target and
// along its corridor halved (what the clutter witness's closer and tight places allow); otherwise the same.
TEST(SlotTable, ATightAwaySlotRequestHasTheTightGapAndHalfTheKeepOut) {
  scene::ClutterParams cp;
  cp.objects = 15;
  cp.seed = 1;
  const scene::Problem p = scene::generate_clutter(cp).problem;
  const SymbolicTask sym = build_symbolic_task(p, arm_reach(p, yumi(), reasoning::MotionParams{}), SymbolicOptions{});
  const TaskGeometry g(sym);
  const SlotParams sp;
  SlotTable slots(g, p, sp);
  int object = -1, away = -1;
  for (size_t o = 1; o < sym.objects.size() && away < 0; ++o)
    for (size_t k = 0; k < sym.objects[o].slots.size(); ++k)
      if (sym.objects[o].slots[k].kind == Slot::Kind::Away) {
        object = static_cast<int>(o);
        away = static_cast<int>(k);
        break;
      }
  ASSERT_GE(away, 0);
  const reasoning::PlacementRequest normal = slots.request(object, away, 0, 7);
  const reasoning::PlacementRequest tight = slots.request(object, away, 0, 7, nullptr, true);
  EXPECT_DOUBLE_EQ(normal.gap, sp.gap);
  EXPECT_DOUBLE_EQ(tight.gap, sp.tight_gap);
  EXPECT_LT(sp.tight_gap, sp.gap);
  ASSERT_FALSE(normal.keep_out.empty());
  // The target's discs: radius halved (the corridor's discs are spaced by half the radius, so more of them).
  EXPECT_DOUBLE_EQ(normal.keep_out.front().second, sp.keep_out_radius);
  EXPECT_DOUBLE_EQ(tight.keep_out.front().second, 0.5 * sp.keep_out_radius);
  EXPECT_TRUE(normal.keep_out.front().first.isApprox(tight.keep_out.front().first));
  EXPECT_EQ(normal.center, tight.center);
  EXPECT_EQ(normal.size, tight.size);
  EXPECT_EQ(normal.occupied.size(), tight.occupied.size());
  EXPECT_EQ(normal.seed, tight.seed);
}

}  // namespace
}  // namespace htamp::tamp
