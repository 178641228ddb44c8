// Heavy (ctest -L heavy): HTAMP on the scripted pick-and-place scenes, seeds 1..20, each plan executed in
// MuJoCo and judged by the physics; at least 19 of 20 must succeed. Prints the planning times. Also one
// clutter scene, solved and executed.
#include <gtest/gtest.h>

#include <cstdio>

#include "geometry/model_paths.h"
#include "motion/ompl_logging.h"
#include "scene/clutter.h"
#include "sim/pick_place.h"
#include "sim/plan_runner.h"
#include "tamp/htamp_planner.h"

namespace htamp::tamp {
namespace {

TEST(HtampHeavy, PickPlaceSweepHoldsInPhysics) {
  motion::quiet_ompl_logging();
  const geometry::RobotModel robot = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
  int ok = 0;
  double worst = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const sim::PickPlaceScene s = sim::make_pick_place_scene(seed);
    HtampOptions o;
    o.seed = seed;
    const HtampResult r = solve_htamp(s.problem, robot, o);
    bool success = false;
    if (r.status == HtampResult::Status::Solved) {
      sim::PlanRunner runner(s.problem, sim::RunOptions{});
      success = runner.run(r.hybrid, "plan").success();
    }
    worst = std::max(worst, r.times.total);
    std::printf("seed %2llu: %s, planning %.3f s, physics %s\n", static_cast<unsigned long long>(seed),
                status_name(r.status), r.times.total, success ? "success" : "failure");
    ok += success ? 1 : 0;
  }
  std::printf("%d/20 in physics, slowest planning %.3f s\n", ok, worst);
  EXPECT_GE(ok, 19);
}

// Clutter-15 seed 3 (generator with finger-wide ring gaps, clutter.h): solved by carrying ring blockers
// away, and in MuJoCo the arm ends up holding the red target. The full verdict (nothing else disturbed) is
// printed but not asserted yet: the executed motions still tip or push unmanipulated objects (docs/tamp.md).
TEST(HtampHeavy, ClutterFifteenSeedThreeHoldsTheTargetInPhysics) {
  motion::quiet_ompl_logging();
  const geometry::RobotModel robot = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
  scene::ClutterParams cp;
  cp.objects = 15;
  cp.seed = 3;
  const scene::ClutterScene cs = scene::generate_clutter(cp);
  HtampOptions o;
  o.timeout = 30;
  const HtampResult r = solve_htamp(cs.problem, robot, o);
  ASSERT_EQ(r.status, HtampResult::Status::Solved) << r.message;
  ASSERT_FALSE(r.plan.empty());
  EXPECT_EQ(r.plan.back().rfind("(pickup ", 0), 0u) << r.plan.back();
  EXPECT_NE(r.plan.back().find(" red "), std::string::npos) << r.plan.back();
  sim::PlanRunner runner(cs.problem, sim::RunOptions{});
  const sim::Verdict v = runner.run(r.hybrid, "plan");
  std::printf("clutter-15 seed 3: %zu actions, planning %.3f s, goal %s, physics %s\n", r.plan.size(), r.times.total,
              v.goal_met ? "met" : "not met", v.success() ? "success" : "failure");
  EXPECT_TRUE(v.goal_met);
}

}  // namespace
}  // namespace htamp::tamp
