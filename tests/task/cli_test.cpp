// `htamp pddl` as issue 3 specifies it: the plan on stdout in IPC form, statistics on stderr, and the exit
// codes 0 (plan found), 1 (proved unsolvable), 2 (bad input, with file:line:column). Runs the built binary.
#include <gtest/gtest.h>

#include <fstream>

#include "../run_htamp.h"

namespace htamp::task {
namespace {

using htamp::testing::run_htamp;

const std::string kData = HTAMP_PDDL_TEST_DATA;

TEST(PddlCli, PlanFoundExitsZeroWithIpcActions) {
  const auto r = run_htamp("pddl " + kData + "/gripper-domain.pddl " + kData + "/gripper-4.pddl");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("(pick "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("validator: plan valid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expanded "), std::string::npos) << r.output;
}

TEST(PddlCli, ProvedUnsolvableExitsOne) {
  const auto r = run_htamp("pddl " + kData + "/blocks-domain.pddl " + kData + "/unsolvable.pddl");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("proven unsolvable"), std::string::npos) << r.output;
}

TEST(PddlCli, MalformedProblemExitsTwoWithItsLocation) {
  const std::string bad = ::testing::TempDir() + "/htamp_pddl_cli_bad.pddl";
  std::ofstream(bad) << "(define (problem p) (:domain gripper)\n  (:objects rooma - room)\n  (:init (at-robby rooma)\n";
  const auto r = run_htamp("pddl " + kData + "/gripper-domain.pddl " + bad);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(bad + ":"), std::string::npos) << r.output;  // file:line:column
}

TEST(PddlCli, MissingFileExitsTwo) {
  const auto r = run_htamp("pddl " + kData + "/gripper-domain.pddl " + kData + "/no-such-problem.pddl");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no-such-problem.pddl"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace htamp::task
