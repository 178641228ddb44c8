// The arm motion planner end to end: paths among table objects that survive a 4x finer re-validation,
// reproducibility per seed, honest failures (invalid endpoints, an enclosed held object) within the budget.
#include <algorithm>
#include <chrono>

#include "geometry/ik.h"
#include "motion_fixture.h"

namespace htamp::motion::testing {
namespace {

class PlannerTest : public MotionTest {
 protected:
  // The first seed (from 1) whose table query for the arm needs a search: the straight segment is blocked.
  static uint64_t seed_needing_search(Arm arm) {
    for (uint64_t seed = 1; seed < 200; ++seed) {
      CollisionWorld w = make_world();
      MotionQuery q;
      if (!table_query(w, arm, seed, 30, q)) continue;
      ArmStateChecker states(w, arm);
      const geometry::ArmKinematics kin(w.model(), arm);
      EdgeChecker edges(states, kin);
      if (!edges.valid(q.start, q.goal)) return seed;
    }
    return 0;
  }
};

TEST_F(PlannerTest, SolvesTableQueriesWithFinelyValidPaths) {
  for (Arm arm : {Arm::Left, Arm::Right})
    for (uint64_t seed : {1, 2, 3, 4}) {
      CollisionWorld w = make_world();
      MotionQuery q;
      ASSERT_TRUE(table_query(w, arm, seed, 30, q)) << seed;
      ArmMotionPlanner planner(w);
      const MotionPlan plan = planner.plan(q);
      ASSERT_TRUE(plan.ok()) << geometry::arm_name(arm) << " seed " << seed << ": " << plan.message;
      expect_valid_finely(w, q, plan.path);
      expect_valid_finely(w, q, plan.raw_path);
      EXPECT_LE(plan.stats.waypoints, plan.stats.raw_waypoints);
      EXPECT_LE(plan.stats.length, plan.stats.raw_length + 1e-9);
      EXPECT_GT(plan.stats.state_checks, 0);
    }
  // And one that needs the search (and its shortcutting).
  const uint64_t seed = seed_needing_search(Arm::Left);
  ASSERT_NE(seed, 0u);
  CollisionWorld w = make_world();
  MotionQuery q;
  ASSERT_TRUE(table_query(w, Arm::Left, seed, 30, q));
  const MotionPlan plan = ArmMotionPlanner(w).plan(q);
  ASSERT_TRUE(plan.ok()) << plan.message;
  EXPECT_GT(plan.stats.tree_states, 0u);
  expect_valid_finely(w, q, plan.path);
  expect_valid_finely(w, q, plan.raw_path);
}

TEST_F(PlannerTest, SameSeedSamePath) {
  const uint64_t seed = seed_needing_search(Arm::Right);
  ASSERT_NE(seed, 0u);
  auto plan_with = [&](uint64_t planner_seed, int warmup_plans) {
    CollisionWorld w = make_world();
    MotionQuery q;
    EXPECT_TRUE(table_query(w, Arm::Right, seed, 30, q));
    ArmMotionPlanner planner(w);
    // Other planning calls before this one must not change its result (OMPL's global seed sequence moves).
    for (int i = 0; i < warmup_plans; ++i) {
      MotionQuery other = q;
      other.seed = 1000 + i;
      planner.plan(other);
    }
    q.seed = planner_seed;
    return planner.plan(q);
  };
  const MotionPlan a = plan_with(seed, 0), b = plan_with(seed, 3), c = plan_with(seed + 1, 0);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(a.raw_path, b.raw_path);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.stats.state_checks, b.stats.state_checks);
  EXPECT_NE(a.raw_path, c.raw_path);  // another seed explores differently
}

TEST_F(PlannerTest, PlanningLeavesTheWorldAsItWas) {
  CollisionWorld w = make_world();
  MotionQuery q;
  ASSERT_TRUE(table_query(w, Arm::Left, 2, 25, q));
  const geometry::RobotState before = w.robot_state();
  ArmMotionPlanner(w).plan(q);
  EXPECT_EQ(w.robot_state().q(Arm::Left), before.q(Arm::Left));
  EXPECT_EQ(w.robot_state().q(Arm::Right), before.q(Arm::Right));
  EXPECT_FALSE(w.robot_in_collision());
}

TEST_F(PlannerTest, InvalidEndpointsAreReportedWithWhatIsInTheWay) {
  CollisionWorld w = make_world();
  MotionQuery q;
  ASSERT_TRUE(table_query(w, Arm::Left, 3, 20, q));
  // Something right where the goal's gripper will be (wider than the open fingers), clear of the start.
  const geometry::ArmKinematics kin(*model_, Arm::Left);
  w.add_object("intruder", collision::ObjectKind::Movable,
               {geometry::PlacedShape{Shape{Shape::Kind::Box, {0.07, 0.07, 0.02}}, Pose::Identity()}}, kin.tcp(q.goal));
  w.set_arm(Arm::Left, q.start);
  ASSERT_FALSE(w.check_arm(Arm::Left).collision) << w.describe(w.check_arm(Arm::Left, collision::QueryMode::AllObjects));
  ArmMotionPlanner planner(w);
  const MotionPlan bad_goal = planner.plan(q);
  EXPECT_EQ(bad_goal.status, MotionStatus::InvalidGoal);
  EXPECT_TRUE(bad_goal.path.empty());
  const std::vector<std::string> names = blocking_names(w, bad_goal);
  EXPECT_NE(std::find(names.begin(), names.end(), "intruder"), names.end());
  EXPECT_NE(bad_goal.message.find("intruder"), std::string::npos);

  MotionQuery out_of_limits = q;
  out_of_limits.start[3] = model_->arm(Arm::Left).lower[3] - 0.1;
  const MotionPlan bad_start = planner.plan(out_of_limits);
  EXPECT_EQ(bad_start.status, MotionStatus::InvalidStart);
  EXPECT_NE(bad_start.message.find("limits"), std::string::npos);
}

// A held object whose far part is locked inside a closed cage: no motion can take it out, so a goal that
// puts it elsewhere is unreachable although start and goal are both collision-free.
TEST_F(PlannerTest, EnclosedHeldObjectFailsWithinItsBudget) {
  CollisionWorld w = make_world();
  const geometry::ArmKinematics kin(*model_, Arm::Left);
  const ArmConfig start = collision::yumi_home_state().q(Arm::Left);
  ArmConfig goal = start;
  goal[0] += 0.6;
  goal[3] -= 0.4;
  const Pose tcp = kin.tcp(start);
  // The "dumbbell": a small part between the fingers and a 3 cm cube 25 cm further along the TCP z axis.
  const Eigen::Vector3d far = tcp.translation() + 0.25 * tcp.linear().col(2);
  Pose far_in_object = Pose::Identity();
  far_in_object.translation() = Eigen::Vector3d(0, 0, 0.25);
  const collision::ObjectId held = w.add_object(
      "dumbbell", collision::ObjectKind::Movable,
      {geometry::PlacedShape{Shape{Shape::Kind::Box, {0.01, 0.01, 0.01}}, Pose::Identity()},
       geometry::PlacedShape{Shape{Shape::Kind::Box, {0.03, 0.03, 0.03}}, far_in_object}},
      tcp);
  w.attach(held, Arm::Left);
  // A closed cage (inner 9 cm, 1 cm walls) around the far part.
  const double h = 0.05;  // wall centre distance
  const char* names[6] = {"cage_px", "cage_nx", "cage_py", "cage_ny", "cage_pz", "cage_nz"};
  for (int i = 0; i < 6; ++i) {
    const int axis = i / 2;
    const double sign = i % 2 == 0 ? 1 : -1;
    Eigen::Vector3d dims = Eigen::Vector3d::Constant(0.11);
    dims[axis] = 0.01;
    Pose p = Pose::Identity();
    p.translation() = far;
    p.translation()[axis] += sign * h;
    w.add_object(names[i], collision::ObjectKind::Obstacle, {geometry::PlacedShape{Shape{Shape::Kind::Box, dims}, Pose::Identity()}}, p);
  }
  w.set_arm(Arm::Left, goal);
  ASSERT_FALSE(w.check_arm(Arm::Left).collision) << w.describe(w.check_arm(Arm::Left, collision::QueryMode::AllObjects));
  w.set_arm(Arm::Left, start);
  ASSERT_FALSE(w.check_arm(Arm::Left).collision) << w.describe(w.check_arm(Arm::Left, collision::QueryMode::AllObjects));

  MotionQuery q;
  q.arm = Arm::Left;
  q.start = start;
  q.goal = goal;
  q.seed = 5;
  q.time_budget = 0.3;
  const MotionPlan plan = ArmMotionPlanner(w).plan(q);
  EXPECT_EQ(plan.status, MotionStatus::Timeout);
  EXPECT_TRUE(plan.path.empty());
  EXPECT_GE(plan.stats.planning_seconds, 0.25);
  EXPECT_LT(plan.stats.planning_seconds, 1.5);  // stops at its budget (generous bound, not a speed test)
  ASSERT_FALSE(plan.blockers.empty());
  EXPECT_EQ(w.object_name(plan.blockers.front().object).rfind("cage_", 0), 0u);

  // Bounded by iterations instead (what HTAMP uses): it stops at exactly that count, and a repeat with the
  // same seed grows the very same trees — the answer does not depend on how busy the machine is.
  q.iteration_budget = 400;
  q.time_budget = 30;
  const MotionPlan first = ArmMotionPlanner(w).plan(q);
  const MotionPlan again = ArmMotionPlanner(w).plan(q);
  EXPECT_EQ(first.status, MotionStatus::Timeout);
  EXPECT_EQ(first.stats.iterations, 401u);  // the 401st termination check ends it
  EXPECT_EQ(again.stats.iterations, first.stats.iterations);
  EXPECT_EQ(again.stats.tree_states, first.stats.tree_states);
  EXPECT_EQ(again.stats.state_checks, first.stats.state_checks);
}

// The largest tilt from upright of the held object along a path, sampled at 0.01 rad (max-norm) per step.
double max_held_tilt(CollisionWorld& w, Arm arm, collision::ObjectId held, const std::vector<ArmConfig>& path) {
  double worst = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i + 1] - path[i]).cwiseAbs().maxCoeff() / 0.01)));
    for (int k = 0; k <= n; ++k) {
      w.set_arm(arm, path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n));
      worst = std::max(worst, std::acos(std::clamp(w.object_pose(held).linear()(2, 2), -1.0, 1.0)));
    }
  }
  return worst;
}

// Two IK solutions of one hand pose, far apart along the arm's redundancy: the straight joint-space line
// between them turns the hand, and a held part with it, although both ends hold it upright. With a limit
// the planned path keeps the part within it; without one (the default) the straight line is taken.
TEST_F(PlannerTest, AHeldPartStaysUprightAlongThePath) {
  CollisionWorld w = make_world();
  const Arm arm = Arm::Left;
  const geometry::ArmKinematics kin(*model_, arm);
  const geometry::IkSolver ik(*model_, arm);
  const ArmConfig home = collision::yumi_home_state().q(arm);
  Pose upright = kin.tcp(home);
  upright.linear().setIdentity();
  const collision::ObjectId held = w.add_object(
      "part", collision::ObjectKind::Movable, {geometry::PlacedShape{Shape{Shape::Kind::Box, {0.02, 0.02, 0.02}}, Pose::Identity()}},
      upright);
  w.attach(held, arm);
  geometry::IkRequest r;
  r.target = kin.tcp(home);
  r.preferred = home;
  r.max_solutions = 8;
  r.max_attempts = 200;
  r.seed = 3;
  r.accept = [&](const ArmConfig& q) {
    w.set_arm(arm, q);
    return !w.check_arm(arm).collision;
  };
  const geometry::IkResult solutions = ik.solve(r);
  ASSERT_GE(solutions.solutions.size(), 2u);
  // The pair whose straight line tilts the part the most.
  ArmConfig a = home, b = home;
  double straight = 0;
  for (const ArmConfig& p : solutions.solutions)
    for (const ArmConfig& q : solutions.solutions) {
      const double t = max_held_tilt(w, arm, held, {p, q});
      if (t > straight) straight = t, a = p, b = q;
    }
  ASSERT_GT(straight, 0.8) << "the test needs two solutions whose straight line tilts the part";

  MotionQuery q;
  q.arm = arm;
  q.start = a;
  q.goal = b;
  q.seed = 2;
  q.iteration_budget = 20000;
  q.time_budget = 30;
  MotionPlannerOptions keep_upright;
  keep_upright.max_held_tilt = 0.5;
  const MotionPlan limited = ArmMotionPlanner(w, keep_upright).plan(q);
  ASSERT_TRUE(limited.ok()) << limited.message;
  EXPECT_LE(max_held_tilt(w, arm, held, limited.path), keep_upright.max_held_tilt + 0.02);
  const MotionPlan unlimited = ArmMotionPlanner(w).plan(q);  // the default: no limit
  ASSERT_TRUE(unlimited.ok()) << unlimited.message;
  EXPECT_GT(max_held_tilt(w, arm, held, unlimited.path), 0.8);
}

}  // namespace
}  // namespace htamp::motion::testing
