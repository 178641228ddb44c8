// The scripted pick-and-place (script/pick_place.h) and the free-motion planner it is handed: a grasp
// given up after its transfer was planned leaves no trace in the planner's world.
#include "script/pick_place.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../yumi_model.h"

namespace htamp::script {
namespace {

using geometry::Arm;
using geometry::ArmConfig;
using geometry::Pose;

// Straight-line motions; refuses the first carried motion. Records what the script tells it.
class RefusesFirstTransfer : public FreeMotionPlanner {
 public:
  std::optional<std::vector<ArmConfig>> plan(Arm, const ArmConfig& start, const ArmConfig& goal) override {
    log.push_back(holding ? "plan while holding" : "plan");
    return std::vector<ArmConfig>{start, goal};
  }
  std::optional<std::vector<ArmConfig>> plan_holding(Arm, const ArmConfig& start, const ArmConfig& goal,
                                                     const std::string& object, const Pose&) override {
    log.push_back("plan_holding " + object);
    holding = true;  // the object is in the hand now, as in a collision world
    if (++transfers == 1) return std::nullopt;
    return std::vector<ArmConfig>{start, goal};
  }
  void object_placed(const std::string& object, const Pose& at) override {
    log.push_back("placed " + object);
    holding = false;
    placed_at.push_back(at);
  }
  std::vector<std::string> log;
  std::vector<Pose> placed_at;
  bool holding = false;
  int transfers = 0;
};

TEST(PickPlaceScript, AGraspGivenUpAfterItsTransferPutsTheObjectBack) {
  const PickPlaceScene s = make_pick_place_scene(1);
  RefusesFirstTransfer motion;
  PickPlaceOptions o;
  o.seed = 1;
  o.motion_planner = &motion;
  const PickPlaceScript script = script_pick_place(s.problem, s.object, s.goal_region, s.arm, testing::yumi(), o);
  ASSERT_TRUE(script.ok) << script.message;
  ASSERT_EQ(motion.transfers, 2) << "the scene must offer a second grasp";
  // After the refused transfer the object is put back where it stands before anything else is planned.
  const auto refused = std::find(motion.log.begin(), motion.log.end(), "plan_holding " + s.object);
  ASSERT_NE(refused, motion.log.end());
  ASSERT_NE(refused + 1, motion.log.end());
  EXPECT_EQ(*(refused + 1), "placed " + s.object);
  ASSERT_FALSE(motion.placed_at.empty());
  EXPECT_TRUE(motion.placed_at.front().isApprox(s.problem.find_movable(s.object)->pose, 1e-12));
  for (const std::string& entry : motion.log) EXPECT_NE(entry, "plan while holding");
}

}  // namespace
}  // namespace htamp::script
