// Heavy (ctest -L heavy): HTAMP on the scripted pick-and-place scenes, seeds 1..20, each plan executed in
// MuJoCo and judged by the physics; at least 19 of 20 must succeed. Prints the planning times.
#include <gtest/gtest.h>

#include <cstdio>

#include "geometry/model_paths.h"
#include "motion/ompl_logging.h"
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

}  // namespace
}  // namespace htamp::tamp
