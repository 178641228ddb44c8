// Heavy (ctest -L heavy): HTAMP on the scripted pick-and-place scenes, seeds 1..20, each plan executed in
// MuJoCo and judged by the physics; at least 19 of 20 must succeed. Prints the planning times. Also one
// clutter scene and the tray/shelf scene, solved and executed.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "geometry/model_paths.h"
#include "motion/ompl_logging.h"
#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "script/pick_place.h"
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
    const script::PickPlaceScene s = script::make_pick_place_scene(seed);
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

// Clutter-15 seeds 1-4 (the paper's cluttered table, side grasps): each is solved by carrying ring blockers
// away, and in MuJoCo the full verdict holds — the red target is held, and nothing else fell, tipped or
// was moved more than 2 cm without being manipulated. Seed 5 is planned too but its plan still tips obj03:
// the free motion home after putting it down touches it (docs/tamp.md, "Status").
TEST(HtampHeavy, ClutterFifteenSucceedsUnderTheFullPhysicsVerdict) {
  motion::quiet_ompl_logging();
  const geometry::RobotModel robot = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("clutter-15 seed " + std::to_string(seed));
    scene::ClutterParams cp;
    cp.objects = 15;
    cp.seed = seed;
    const scene::ClutterScene cs = scene::generate_clutter(cp);
    HtampOptions o;
    o.timeout = 60;
    const HtampResult r = solve_htamp(cs.problem, robot, o);
    ASSERT_EQ(r.status, HtampResult::Status::Solved) << r.message;
    ASSERT_FALSE(r.plan.empty());
    EXPECT_EQ(r.plan.back().rfind("(pickup ", 0), 0u) << r.plan.back();
    EXPECT_NE(r.plan.back().find(" red "), std::string::npos) << r.plan.back();
    sim::PlanRunner runner(cs.problem, sim::RunOptions{});
    const sim::Verdict v = runner.run(r.hybrid, "plan");
    std::printf("clutter-15 seed %llu: %zu actions, planning %.3f s, physics %s\n",
                static_cast<unsigned long long>(seed), r.plan.size(), r.times.total, v.success() ? "success" : "failure");
    EXPECT_TRUE(v.goal_met);
    EXPECT_FALSE(v.diverged);
    for (const std::string& d : v.damage) ADD_FAILURE() << d;
    EXPECT_TRUE(v.success());
  }
}

// A tray/shelf scene at one planner seed, planned with stacking and hand-overs through the middle and
// executed in MuJoCo open loop: every goal literal holds and nothing else is disturbed (the full
// verdict), in at most 36 actions, the fewest this encoding allows (C, H and D 4 each; A, B and I 8 each
// through the middle). results/htamp/tray_shelf has the sweeps over 20 and 10 more seeds.
void expect_tray_shelf_holds(const std::string& file, uint64_t seed, const char* stacking_arm) {
  motion::quiet_ompl_logging();
  const geometry::RobotModel robot = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
  const scene::Problem p = scene::load_problem_file(std::string(HTAMP_SOURCE_DIR) + "/domains/tray_shelf/" + file);
  HtampOptions o;
  o.seed = seed;
  const HtampResult r = solve_htamp(p, robot, o);
  ASSERT_EQ(r.status, HtampResult::Status::Solved) << r.message;
  ASSERT_FALSE(r.plan.empty());
  EXPECT_EQ(r.plan.back().rfind(std::string("(stack ") + stacking_arm + " b ", 0), 0u) << r.plan.back();
  EXPECT_LE(r.plan.size(), 36u);
  sim::PlanRunner runner(p, sim::RunOptions{});
  const sim::Verdict v = runner.run(r.hybrid, "plan");
  std::printf("%s seed %llu: %zu actions, planning %.3f s, physics %s\n%s\n", file.c_str(),
              static_cast<unsigned long long>(seed), r.plan.size(), r.times.total, v.success() ? "success" : "failure",
              sim::verdict_to_json(v).c_str());
  ASSERT_EQ(v.literals.size(), 4u);
  for (const sim::LiteralOutcome& l : v.literals) EXPECT_TRUE(l.holds) << l.literal << ": " << l.reason;
  EXPECT_TRUE(v.damage.empty()) << sim::verdict_to_json(v);
  EXPECT_TRUE(v.success());
}

// The paper's Fig. 1 (C into shelf 2, D out of the middle, A, B and I handed from the right arm to the
// left, B stacked on A).
TEST(HtampHeavy, TrayShelfSeedSevenHoldsInPhysics) { expect_tray_shelf_holds("tray_shelf.yaml", 7, "larm"); }

// Mirrored left-right: the arms swap roles, the right arm stacks.
TEST(HtampHeavy, MirroredTrayShelfSeedSevenHoldsInPhysics) {
  expect_tray_shelf_holds("tray_shelf_mirrored.yaml", 7, "rarm");
}

}  // namespace
}  // namespace htamp::tamp
