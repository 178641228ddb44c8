// Segment validation at the stated resolution: the checked states are close enough in joint space and in
// TCP space, and a segment through an obstacle is rejected with the right last valid fraction.
#include "motion/edge_checker.h"
#include "motion_fixture.h"

namespace htamp::motion::testing {
namespace {

class EdgeCheckerTest : public MotionTest {};

ArmConfig home_left() { return collision::yumi_home_state().q(Arm::Left); }
ArmConfig swung_left() {
  ArmConfig d;
  d << 0.9, 0.3, -0.4, 0.3, 1.0, -0.5, 0.8;
  return home_left() + d;
}

TEST_F(EdgeCheckerTest, CheckpointsRespectJointAndTcpSteps) {
  CollisionWorld w = make_world();
  ArmStateChecker states(w, Arm::Left);
  const geometry::ArmKinematics kin(*model_, Arm::Left);
  EdgeChecker edges(states, kin);
  const ArmConfig a = home_left(), b = swung_left();
  const std::vector<double> ts = edges.checkpoints(a, b);
  ASSERT_GE(ts.size(), 50u);  // 1.0 rad on joint 5 alone needs 50 joint steps
  EXPECT_DOUBLE_EQ(ts.back(), 1.0);
  double prev_t = 0;
  Eigen::Vector3d prev_p = kin.tcp(a).translation();
  for (double t : ts) {
    EXPECT_GT(t, prev_t);
    const ArmConfig q = a + t * (b - a), q_prev = a + prev_t * (b - a);
    EXPECT_LE((q - q_prev).cwiseAbs().maxCoeff(), 0.02 + 1e-12);
    const Eigen::Vector3d p = kin.tcp(q).translation();
    EXPECT_LE((p - prev_p).norm(), 0.01 + 1e-12);
    prev_t = t;
    prev_p = p;
  }
}

TEST_F(EdgeCheckerTest, TcpStepRefinesWhereTheArmSweepsFast) {
  CollisionWorld w = make_world();
  ArmStateChecker states(w, Arm::Left);
  const geometry::ArmKinematics kin(*model_, Arm::Left);
  // With coarse 0.1 rad joint steps, swinging joint 1 (the whole arm, TCP ~0.3 m from its axis) moves the
  // TCP about 3 cm per step: the 1 cm TCP bound must split those steps.
  EdgeChecker joint_only(states, kin, EdgeResolution{0.1, 1.0, 20000});
  EdgeChecker both(states, kin, EdgeResolution{0.1, 0.01, 20000});
  ArmConfig b = home_left();
  b[0] += 0.3;
  const size_t n_joint = joint_only.checkpoints(home_left(), b).size();
  const std::vector<double> ts = both.checkpoints(home_left(), b);
  EXPECT_EQ(n_joint, 3u);
  EXPECT_GT(ts.size(), 2 * n_joint);
  Eigen::Vector3d prev = kin.tcp(home_left()).translation();
  for (double t : ts) {
    const Eigen::Vector3d p = kin.tcp(home_left() + t * (b - home_left())).translation();
    EXPECT_LE((p - prev).norm(), 0.01 + 1e-12);
    prev = p;
  }
}

TEST_F(EdgeCheckerTest, RejectsASegmentThroughAnObstacle) {
  CollisionWorld w = make_world();
  const geometry::ArmKinematics kin(*model_, Arm::Left);
  // Joint 1 swings the arm outwards: the TCP's arc passes the block, both ends are clear of it.
  const ArmConfig a = home_left();
  ArmConfig b = a;
  b[0] += 0.8;
  const Eigen::Vector3d mid = kin.tcp(a + 0.5 * (b - a)).translation();
  Pose p = Pose::Identity();
  p.translation() = mid;
  w.add_object("block", collision::ObjectKind::Obstacle,
               {geometry::PlacedShape{Shape{Shape::Kind::Box, {0.05, 0.05, 0.05}}, Pose::Identity()}}, p);
  ArmStateChecker states(w, Arm::Left);
  ASSERT_TRUE(states.valid(a));
  ASSERT_TRUE(states.valid(b));
  ASSERT_FALSE(states.valid(a + 0.5 * (b - a)));
  EdgeChecker edges(states, kin);
  EXPECT_FALSE(edges.valid(a, b));
  EXPECT_FALSE(edges.valid(b, a));
  double last = -1;
  EXPECT_FALSE(edges.valid(a, b, last));
  EXPECT_GT(last, 0.0);
  EXPECT_LT(last, 0.5);
  EXPECT_TRUE(states.valid(a + last * (b - a)));
  EXPECT_EQ(states.object_hits().at(w.find_object("block")) > 0, true);
  EXPECT_EQ(states.robot_hits(), 0);
  // Without the block the same segment is fine.
  w.remove_object(w.find_object("block"));
  EXPECT_TRUE(edges.valid(a, b));
  EXPECT_TRUE(edges.valid(a, b, last));
  EXPECT_EQ(last, 1.0);
}

TEST_F(EdgeCheckerTest, OutOfLimitsIsInvalid) {
  CollisionWorld w = make_world();
  ArmStateChecker states(w, Arm::Left);
  ArmConfig q = home_left();
  q[1] = model_->arm(Arm::Left).upper[1] + 0.01;
  EXPECT_FALSE(states.valid(q));
}

}  // namespace
}  // namespace htamp::motion::testing
