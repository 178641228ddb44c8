// Command-line values that CLI11 alone would misread: negative seeds and time limits are refused (exit 2),
// and a time limit far beyond the clock's range is simply no limit.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "../run_htamp.h"

namespace htamp::cli {
namespace {

using htamp::testing::run_htamp;

const std::string kSource = HTAMP_SOURCE_DIR;
const std::string kGripper = kSource + "/tests/pddl/data/gripper-domain.pddl " + kSource + "/tests/pddl/data/gripper-4.pddl";

TEST(Arguments, SeedMinusOneIsRefusedNotReadAs2To64Minus1) {
  const auto r = run_htamp("generate clutter --objects 15 --seed -1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("non-negative decimal integer"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("18446744073709551615"), std::string::npos) << r.output;
}

TEST(Arguments, SeedsAreDecimal) {
  // strtoull would read 010 as 8 and 0x10 as 16.
  EXPECT_EQ(run_htamp("generate clutter --objects 15 --seed 0x10").exit_code, 2);
  const auto decimal = run_htamp("generate clutter --objects 15 --seed 010");
  const auto ten = run_htamp("generate clutter --objects 15 --seed 10");
  ASSERT_EQ(ten.exit_code, 0) << ten.output;
  EXPECT_EQ(decimal.exit_code, 0) << decimal.output;
  EXPECT_EQ(decimal.output, ten.output);
}

TEST(Arguments, NegativeOrNanPddlTimeoutIsRefused) {
  for (const char* t : {"-1", "nan", "inf", "1e400"}) {
    const auto r = run_htamp("pddl " + kGripper + " --timeout " + t);
    EXPECT_EQ(r.exit_code, 2) << t << ": " << r.output;
    EXPECT_NE(r.output.find("seconds"), std::string::npos) << t << ": " << r.output;
  }
}

TEST(Arguments, PddlTimeoutOf1e10SecondsIsNoLimitRatherThanExpiredAtOnce) {
  const auto r = run_htamp("pddl " + kGripper + " --timeout 1e10");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("validator: plan valid"), std::string::npos) << r.output;
}

TEST(Arguments, SolveTimeoutOf1e10SecondsSolves) {
  const auto r = run_htamp("solve " + kSource + "/domains/stacking/two_boxes.yaml --timeout 1e10");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("timeout"), std::string::npos) << r.output;
}

// domains/stacking/two_boxes.yaml (goal: (on B A), its last line) with one more goal line, written to a
// temporary file; the test data must be there.
std::string two_boxes_with_goal(const std::string& literal, const std::string& name) {
  std::ifstream in(kSource + "/domains/stacking/two_boxes.yaml");
  if (!in) throw std::runtime_error("test data missing: domains/stacking/two_boxes.yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text.str() << "  - " << literal << "\n";
  return path;
}

TEST(Goals, AGoalLineWrittenTwiceSolvesLikeOnce) {
  // Two copies of (on B A) once asked the planner for two goal slots: the search ran into its time limit.
  const std::string twice = two_boxes_with_goal("(on B A)", "htamp_two_boxes_goal_twice.yaml");
  const auto r = run_htamp("solve " + twice + " --timeout 30");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(Goals, ContradictoryGoalsAreRefusedAtLoadWithFileAndLine) {
  const std::string both = two_boxes_with_goal("(on A B)", "htamp_two_boxes_contradiction.yaml");
  const auto r = run_htamp("solve " + both + " --timeout 30");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(both + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("contradicts (on B A)"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace htamp::cli
