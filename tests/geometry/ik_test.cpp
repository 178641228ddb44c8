// IK: round trips on reachable poses, preferred seeds, several distinct solutions, acceptance filter,
// unreachable targets, limits, determinism. No timing assertions (bench ik measures time).
#include <gtest/gtest.h>

#include "core/random.h"

#include "geometry/ik.h"
#include "geometry/model_paths.h"

namespace htamp::geometry {
namespace {

const RobotModel& model() {
  static const RobotModel m = RobotModel::from_urdf_file(default_urdf_path());
  return m;
}

ArmConfig random_config(const ArmChain& c, Random& rng) {
  ArmConfig q;
  for (int k = 0; k < kArmDof; ++k) q[k] = rng.uniform_canonical(c.lower[k], c.upper[k]);
  return q;
}

// A request for the TCP pose of a random in-limit configuration (so the pose is reachable).
IkRequest reachable_request(const IkSolver& s, Random& rng) {
  IkRequest r;
  r.target = s.kinematics().tcp(random_config(s.kinematics().chain(), rng));
  return r;
}

void expect_valid(const IkSolver& s, const IkRequest& r, const ArmConfig& q) {
  EXPECT_TRUE(s.kinematics().within_limits(q)) << q.transpose();
  const auto e = s.error(q, r.target);
  EXPECT_LE(e.position, r.position_tolerance);
  EXPECT_LE(e.orientation, r.orientation_tolerance);
}

TEST(Ik, RoundTripsOnReachablePoses) {
  Random rng(21);
  int solved = 0, total = 0;
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const IkSolver s(model(), arm);
    for (int i = 0; i < 500; ++i) {
      IkRequest r = reachable_request(s, rng);
      r.seed = static_cast<uint64_t>(i);
      const IkResult res = s.solve(r);
      ++total;
      if (!res.ok()) continue;
      ++solved;
      ASSERT_EQ(res.solutions.size(), 1u);
      expect_valid(s, r, res.solutions[0]);
    }
  }
  EXPECT_GE(solved, 0.99 * total) << solved << " of " << total;
}

TEST(Ik, PreferredSeedComesFirst) {
  Random rng(4);
  const IkSolver s(model(), Arm::Left);
  for (int i = 0; i < 50; ++i) {
    const ArmConfig q = random_config(s.kinematics().chain(), rng);
    IkRequest r;
    r.target = s.kinematics().tcp(q);
    r.preferred = q;
    r.max_solutions = 3;
    const IkResult res = s.solve(r);
    ASSERT_TRUE(res.ok());
    // The preferred configuration already solves the pose, so it is found and sorted first.
    EXPECT_LT((res.solutions[0] - q).cwiseAbs().maxCoeff(), 1e-3);
    for (size_t j = 1; j < res.solutions.size(); ++j) {
      EXPECT_LE((res.solutions[j - 1] - q).norm(), (res.solutions[j] - q).norm() + 1e-12);
    }
  }
  // A nearby preferred configuration pulls the answer towards it.
  const ArmConfig q = random_config(s.kinematics().chain(), rng);
  IkRequest r;
  r.target = s.kinematics().tcp(q);
  r.preferred = q + ArmConfig::Constant(0.05);
  const IkResult res = s.solve(r);
  ASSERT_TRUE(res.ok());
  EXPECT_EQ(res.attempts, 1);
  EXPECT_LT((res.solutions[0] - q).norm(), 0.5);
}

TEST(Ik, SeveralDistinctSolutions) {
  Random rng(8);
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const IkSolver s(model(), arm);
    for (int i = 0; i < 10; ++i) {
      IkRequest r = reachable_request(s, rng);
      r.max_solutions = 4;
      r.max_attempts = 200;
      r.seed = static_cast<uint64_t>(100 + i);
      const IkResult res = s.solve(r);
      ASSERT_TRUE(res.ok());
      EXPECT_LE(res.solutions.size(), 4u);
      EXPECT_GE(res.solutions.size(), 2u);  // a 7-DOF arm has a continuum of solutions
      for (size_t a = 0; a < res.solutions.size(); ++a) {
        expect_valid(s, r, res.solutions[a]);
        for (size_t b = 0; b < a; ++b) {
          EXPECT_GT((res.solutions[a] - res.solutions[b]).cwiseAbs().maxCoeff(), r.distinct_threshold);
        }
      }
    }
  }
}

TEST(Ik, AcceptFilterIsHonoured) {
  Random rng(9);
  const IkSolver s(model(), Arm::Right);
  IkRequest r = reachable_request(s, rng);
  r.max_solutions = 3;
  r.max_attempts = 300;
  int calls = 0;
  r.accept = [&](const ArmConfig& q) {
    ++calls;
    return q[0] > 0;  // e.g. "shoulder turned outwards"
  };
  const IkResult res = s.solve(r);
  EXPECT_GT(calls, 0);
  for (const ArmConfig& q : res.solutions) {
    EXPECT_GT(q[0], 0);
    expect_valid(s, r, q);
  }
  // Rejecting everything gives no solution, not a rejected one.
  r.accept = [](const ArmConfig&) { return false; };
  r.max_attempts = 20;
  EXPECT_FALSE(s.solve(r).ok());
}

TEST(Ik, UnreachablePoseHasNoSolution) {
  const IkSolver s(model(), Arm::Left);
  IkRequest r;
  r.target = Pose::Identity();
  r.target.translation() = Eigen::Vector3d(1.5, 0.2, 0.3);  // far beyond the 0.56 m reach
  r.max_attempts = 16;
  const IkResult res = s.solve(r);
  EXPECT_FALSE(res.ok());
  EXPECT_TRUE(res.solutions.empty());
  EXPECT_EQ(res.attempts, 16);
  // Inside the reach sphere but behind the robot's back, pointing into the body: also none.
  r.target.translation() = Eigen::Vector3d(-0.5, 0.0, 0.3);
  EXPECT_FALSE(s.solve(r).ok());
}

TEST(Ik, SolutionsRespectLimitsNearTheBoundary) {
  Random rng(12);
  const IkSolver s(model(), Arm::Left);
  const ArmChain& c = s.kinematics().chain();
  int solved = 0;
  for (int i = 0; i < 50; ++i) {
    ArmConfig q = random_config(c, rng);
    const int k = i % kArmDof;
    q[k] = i % 2 ? c.upper[k] - 1e-3 : c.lower[k] + 1e-3;  // a configuration hugging one limit
    IkRequest r;
    r.target = s.kinematics().tcp(q);
    r.seed = static_cast<uint64_t>(i);
    const IkResult res = s.solve(r);
    for (const ArmConfig& sol : res.solutions) expect_valid(s, r, sol);
    solved += !res.solutions.empty();
  }
  // Every target is the pose of a valid configuration, so IK must find most of them; otherwise the loop
  // above checks nothing.
  EXPECT_GE(solved, 45) << "of 50 reachable targets near a joint limit";
}

TEST(Ik, DeterministicForASeed) {
  Random rng(13);
  const IkSolver s(model(), Arm::Right);
  IkRequest r = reachable_request(s, rng);
  r.max_solutions = 3;
  r.seed = 77;
  const IkResult a = s.solve(r), b = s.solve(r);
  ASSERT_EQ(a.solutions.size(), b.solutions.size());
  EXPECT_EQ(a.attempts, b.attempts);
  for (size_t i = 0; i < a.solutions.size(); ++i) EXPECT_EQ(a.solutions[i], b.solutions[i]);
}

}  // namespace
}  // namespace htamp::geometry
