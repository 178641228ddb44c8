// `htamp solve`: exit codes and output on a small problem (0 solved, 2 bad input) and the hybrid plan file.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "sim/pick_place.h"
#include "sim/plan_json.h"
#include "scene/problem_yaml.h"

namespace {

int run(const std::string& args, std::string* out = nullptr) {
  const std::string cmd = std::string(HTAMP_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) text.append(buf, n);
  const int status = pclose(p);
  if (out) *out = text;
  return WEXITSTATUS(status);
}

std::string temp(const std::string& name) { return testing::TempDir() + "/" + name; }

TEST(SolveCli, SolvesAndWritesThePlan) {
  const std::string problem = temp("pp1.yaml"), plan = temp("pp1.json");
  std::ofstream(problem) << htamp::scene::write_problem_yaml(htamp::sim::make_pick_place_scene(1).problem);
  std::string out;
  EXPECT_EQ(run("solve " + problem + " --seed 1 --out " + plan, &out), 0) << out;
  EXPECT_NE(out.find("status: solved"), std::string::npos) << out;
  EXPECT_NE(out.find("(putdown rarm a"), std::string::npos) << out;
  EXPECT_NE(out.find("geometric reasoning"), std::string::npos) << out;
  const htamp::sim::HybridPlan p = htamp::sim::read_plan_file(plan);
  EXPECT_FALSE(p.steps.empty());
}

TEST(SolveCli, BadInputIsExitTwo) {
  std::string out;
  EXPECT_EQ(run("solve " + temp("does-not-exist.yaml"), &out), 2) << out;
  EXPECT_EQ(run("solve", &out), 2) << out;
}

}  // namespace
