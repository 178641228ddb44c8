// `htamp solve --planner`: every planner prints the same time split and counters; Ap2 on a problem that is
// not a grasp is "not applicable" (exit 1); an unknown planner is bad input (exit 2); Ap1's plan holds in MuJoCo.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../run_htamp.h"
#include "clutter_problem.h"
#include "scene/problem_yaml.h"
#include "plan/plan_json.h"

namespace {

using htamp::testing::run_htamp;

const std::string kTrayShelf = std::string(HTAMP_SOURCE_DIR) + "/domains/tray_shelf/tray_shelf.yaml";

TEST(SolvePlannerCli, Ap2OnTheTrayShelfSceneIsNotApplicable) {
  const auto r = run_htamp("solve " + kTrayShelf + " --planner ap2");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("status: not-applicable"), std::string::npos) << r.output;
}

TEST(SolvePlannerCli, UnknownPlannerIsBadInput) {
  const auto r = run_htamp("solve " + kTrayShelf + " --planner ap9");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(SolvePlannerCli, Ap2PrintsTheCommonTimeSplitAndCounters) {
  const std::string problem = testing::TempDir() + "/c15.yaml";
  std::ofstream(problem) << htamp::scene::write_problem_yaml(htamp::baselines::clutter(15, 1));
  const auto r = run_htamp("solve " + problem + " --planner ap2 --propagations 40");
  EXPECT_EQ(r.exit_code, 1) << r.output;  // 40 propagations (4 s of motion) do not reach a grasp
  EXPECT_NE(r.output.find("planner: ap2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("geometric reasoning"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("counters: motion-planner calls 1, objects moved 0, re-plans 0"), std::string::npos)
      << r.output;
  // Counters Ap2 does not have read as such, not as -1.
  EXPECT_NE(r.output.find("heuristic evaluations n/a, learned facts n/a"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ap2: 4"), std::string::npos) << r.output;  // 40 .. 43 propagations
}

// Ap1 on a generated clutter scene: planned, refined, run in MuJoCo; exit 0 only when the physics says so.
TEST(SolvePlannerCli, Ap1SolvesAClutterSceneThatHoldsInPhysics) {
  const std::string problem = testing::TempDir() + "/ap1_c10.yaml";
  std::ofstream(problem) << htamp::scene::write_problem_yaml(htamp::baselines::clutter(10, 1));
  const auto r = run_htamp("solve " + problem + " --planner ap1 --timeout 0 --execute");  // bounded by restarts
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("planner: ap1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("physics verdict: success"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("re-plans after refinement failures"), std::string::npos) << r.output;
}

}  // namespace
