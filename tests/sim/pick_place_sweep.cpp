// Heavy sweep: the scripted pick-and-place over the 20 benchmark seeds succeeds in physics (friction grasps)
// at least 19 times (the >= 95 % acceptance); results/sim/bench_pick_place.json is the same sweep by the CLI.
#include <gtest/gtest.h>

#include "script/pick_place.h"
#include "sim/plan_runner.h"
#include "script/rrt_free_motion.h"

namespace htamp::sim {
namespace {

TEST(PickPlaceSweep, AtLeast19Of20SeedsSucceed) {
  const geometry::RobotModel robot = geometry::RobotModel::from_urdf_file(geometry::RobotModel::default_urdf_path());
  int successes = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const script::PickPlaceScene s = script::make_pick_place_scene(seed);
    script::PickPlaceOptions o;
    o.seed = seed;
    script::RrtFreeMotion motion(s.problem, robot, seed);
    o.motion_planner = &motion;
    const script::PickPlaceScript script = script::script_pick_place(s.problem, s.object, s.goal_region, s.arm, robot, o);
    if (!script.ok) {
      ADD_FAILURE() << "seed " << seed << ": " << script.message;
      continue;
    }
    PlanRunner runner(s.problem, RunOptions{});
    const Verdict v = runner.run(script.plan, "seed " + std::to_string(seed));
    if (v.success()) ++successes;
    else std::cerr << "seed " << seed << " failed in physics:\n" << verdict_to_json(v);
  }
  EXPECT_GE(successes, 19);
}

}  // namespace
}  // namespace htamp::sim
