// `htamp solve`: exit codes and output on a small problem (0 solved, 2 bad input) and the hybrid plan file.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../run_htamp.h"
#include "script/pick_place.h"
#include "plan/plan_json.h"
#include "scene/problem_yaml.h"

namespace {

using htamp::testing::run_htamp;

std::string temp(const std::string& name) { return testing::TempDir() + "/" + name; }

// Pick-and-place scene 1 written as a problem file of that name; its path.
std::string pick_place_problem(const std::string& name) {
  const std::string file = temp(name);
  std::ofstream(file) << htamp::scene::write_problem_yaml(htamp::script::make_pick_place_scene(1).problem);
  return file;
}

TEST(SolveCli, SolvesAndWritesThePlan) {
  const std::string problem = pick_place_problem("pp1.yaml"), plan = temp("pp1.json");
  const htamp::testing::CommandOutcome r = run_htamp("solve " + problem + " --seed 1 --out " + plan);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string& out = r.output;
  EXPECT_NE(out.find("status: solved"), std::string::npos) << out;
  EXPECT_NE(out.find("(putdown rarm a"), std::string::npos) << out;
  EXPECT_NE(out.find("geometric reasoning"), std::string::npos) << out;
  const htamp::plan::HybridPlan p = htamp::plan::read_plan_file(plan);
  EXPECT_FALSE(p.steps.empty());
}

// The planner's narration and the execution's trace are switched by flags, not the environment.
TEST(SolveCli, LogAndTraceFlagsPrintOnStderr) {
  const std::string problem = pick_place_problem("pp_log.yaml");
  const htamp::testing::CommandOutcome quiet = run_htamp("solve " + problem + " --seed 1 --execute");
  EXPECT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("trial 1: search"), std::string::npos) << quiet.output;
  EXPECT_EQ(quiet.output.find("trace step"), std::string::npos) << quiet.output;
  const htamp::testing::CommandOutcome loud = run_htamp("solve " + problem + " --seed 1 --execute --log --trace");
  EXPECT_EQ(loud.exit_code, 0) << loud.output;
  EXPECT_NE(loud.output.find("trial 1: search"), std::string::npos) << loud.output;
  EXPECT_NE(loud.output.find("trace step"), std::string::npos) << loud.output;
}

// The pick-and-place solve and its execution take far longer than 10 ms: the heartbeat speaks while
// planning and while executing, and not at all with --heartbeat 0.
TEST(SolveCli, HeartbeatSaysTheCommandStillWorks) {
  const std::string problem = pick_place_problem("pp_heartbeat.yaml");
  const htamp::testing::CommandOutcome beating = run_htamp("solve " + problem + " --seed 1 --execute --heartbeat 0.01");
  EXPECT_EQ(beating.exit_code, 0) << beating.output;
  EXPECT_NE(beating.output.find("htamp solve: planning, "), std::string::npos) << beating.output;
  EXPECT_NE(beating.output.find("htamp solve: executing, "), std::string::npos) << beating.output;
  const htamp::testing::CommandOutcome still = run_htamp("solve " + problem + " --seed 1 --execute --heartbeat 0");
  EXPECT_EQ(still.exit_code, 0) << still.output;
  EXPECT_EQ(still.output.find("htamp solve: "), std::string::npos) << still.output;
}

TEST(SolveCli, BadInputIsExitTwo) {
  const htamp::testing::CommandOutcome missing = run_htamp("solve " + temp("does-not-exist.yaml"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  const htamp::testing::CommandOutcome no_args = run_htamp("solve");
  EXPECT_EQ(no_args.exit_code, 2) << no_args.output;
}

}  // namespace
