// The acceptance sweep over the IPC benchmarks (label "heavy": minutes). Every instance is run with
// the 60 s limit of the acceptance criteria through the same pipeline as `htamp pddl`, every plan is
// validated on the lifted PDDL, and the solved counts are checked.
#include <gtest/gtest.h>

#include <filesystem>

#include "task/solve.h"

namespace htamp::task {
namespace {

namespace fs = std::filesystem;

const fs::path kIpc = fs::path(HTAMP_SHARED_DIR) / "benchmarks" / "ipc";

struct Sweep {
  int instances = 0, solved = 0, unsolvable = 0, invalid = 0;
  std::vector<std::string> unsolved;
};

Sweep run(const std::string& domain, int only = 0) {
  Sweep s;
  fs::path dir = kIpc / domain;
  for (int i = 1;; ++i) {
    fs::path p = dir / "instances" / ("instance-" + std::to_string(i) + ".pddl");
    if (!fs::exists(p)) break;
    if (only && i != only) continue;
    ++s.instances;
    SolveOptions o;
    o.timeout_seconds = 60;
    SolveOutcome r = solve_pddl((dir / "domain.pddl").string(), p.string(), o);
    if (r.kind == SolveOutcome::Kind::Solved) {
      ++s.solved;
      if (!r.plan_valid) {
        ++s.invalid;
        ADD_FAILURE() << domain << " " << i << ": " << r.validation_message;
      }
    } else if (r.kind == SolveOutcome::Kind::Unsolvable) {
      ++s.unsolvable;
      s.unsolved.push_back(std::to_string(i) + " (unsolvable)");
    } else {
      s.unsolved.push_back(std::to_string(i) + " (" + to_string(r.kind) + ")");
    }
  }
  return s;
}

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += " " + x;
  return s;
}

class IpcSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    // The full IPC sets are not in the repository (the fast tests' instances are: tests/pddl/data/ipc).
    ASSERT_TRUE(fs::is_directory(kIpc)) << "no benchmarks at " << kIpc;
  }
};

TEST_F(IpcSweep, GripperStrips) {
  Sweep s = run("gripper-round-1-strips");
  EXPECT_EQ(s.solved, s.instances) << list(s.unsolved);
}

TEST_F(IpcSweep, GripperAdl) {
  Sweep s = run("gripper-round-1-adl");
  EXPECT_EQ(s.solved, s.instances) << list(s.unsolved);
}

TEST_F(IpcSweep, MovieAdl) {
  Sweep s = run("movie-round-1-adl");
  EXPECT_EQ(s.solved, s.instances) << list(s.unsolved);
}

TEST_F(IpcSweep, LogisticsAllSolvedButInstance19ProvenUnsolvable) {
  Sweep s = run("logistics-strips-typed");
  EXPECT_EQ(s.solved, s.instances - 1) << list(s.unsolved);
  EXPECT_EQ(s.unsolvable, 1);
  Sweep nineteen = run("logistics-strips-typed", 19);
  EXPECT_EQ(nineteen.unsolvable, 1);
}

TEST_F(IpcSweep, ElevatorEverySolvableInstance) {
  // Every instance is either solved or proven unsolvable (no time-outs).
  Sweep s = run("elevator-adl-full-typed");
  EXPECT_EQ(s.solved + s.unsolvable, s.instances) << list(s.unsolved);
}

TEST_F(IpcSweep, BlocksAtLeast95) {
  Sweep s = run("blocks-strips-typed");
  EXPECT_GE(s.solved, 95) << list(s.unsolved);
}

TEST_F(IpcSweep, DepotsAtLeast20) {
  Sweep s = run("depots-strips-automatic");
  EXPECT_GE(s.solved, 20) << list(s.unsolved);
}

}  // namespace
}  // namespace htamp::task
