// Collision world queries on the real YuMi model with hand-built configurations and objects:
// what must collide, what must not, and which names come back.
#include <algorithm>

#include "core/error.h"
#include "yumi_fixture.h"

namespace htamp::collision::testing {
namespace {

using Names = std::vector<std::string>;

class CollisionWorldTest : public YumiTest {};

TEST_F(CollisionWorldTest, HomeIsFree) {
  CollisionWorld w = make_world();
  add_table(w);
  EXPECT_FALSE(w.robot_in_collision());
  EXPECT_FALSE(w.check_arm(Arm::Left).collision);
  EXPECT_FALSE(w.check_arm(Arm::Right).collision);
}

TEST_F(CollisionWorldTest, ArmAgainstTable) {
  CollisionWorld w = make_world();
  add_table(w);
  w.set_arm(Arm::Left, left_below_table());
  ASSERT_LT(w.tcp_pose(Arm::Left).translation().z(), kTop - 0.02);
  const CollisionReport r = w.check_robot(RobotQuery::whole_robot(QueryMode::AllObjects));
  EXPECT_TRUE(r.collision);
  EXPECT_FALSE(r.robot);
  EXPECT_TRUE(r.movable.empty());
  EXPECT_EQ(w.names(r), Names{"table"});
  EXPECT_TRUE(w.check_arm(Arm::Left).collision);
  EXPECT_FALSE(w.check_arm(Arm::Right).collision);  // only the right arm's links: free

  w.set_arm(Arm::Left, left_above_table());
  EXPECT_FALSE(w.robot_in_collision());
}

TEST_F(CollisionWorldTest, ArmAgainstArm) {
  CollisionWorld w = make_world();
  w.set_arm(Arm::Left, left_into_right_shoulder());
  const CollisionReport r = w.check_robot();
  ASSERT_TRUE(r.collision);
  EXPECT_TRUE(r.robot);
  const std::pair<int, int> pair = std::minmax(r.robot_link_a, r.robot_link_b);
  const std::pair<int, int> expected = std::minmax(link("yumi_link_3_l"), link("yumi_link_1_r"));
  EXPECT_EQ(pair, expected);
  // Each arm alone sees the other as an obstacle.
  EXPECT_TRUE(w.check_arm(Arm::Left).robot);
  EXPECT_TRUE(w.check_arm(Arm::Right).robot);
  // Environment only: nothing there.
  RobotQuery env_only;
  env_only.robot = false;
  EXPECT_FALSE(w.check_robot(env_only).collision);
}

TEST_F(CollisionWorldTest, ArmAgainstObjectAndItsMoves) {
  CollisionWorld w = make_world();
  add_table(w);
  w.set_arm(Arm::Left, left_above_table());
  const Pose tcp = w.tcp_pose(Arm::Left);
  const ObjectId cup = w.add_object("cup", ObjectKind::Movable, cylinder(0.03, 0.1), tcp);
  CollisionReport r = w.check_arm(Arm::Left, QueryMode::AllObjects);
  EXPECT_EQ(w.names(r), Names{"cup"});
  EXPECT_EQ(r.movable, std::vector<ObjectId>{cup});
  EXPECT_TRUE(r.obstacles.empty());

  w.set_object_pose(cup, at(0.3, -0.4, kTop + 0.05));  // away on the table
  EXPECT_FALSE(w.check_arm(Arm::Left).collision);
  w.set_object_pose(cup, tcp);
  EXPECT_TRUE(w.check_arm(Arm::Left).collision);

  w.remove_object(cup);
  EXPECT_FALSE(w.contains(cup));
  EXPECT_EQ(w.find_object("cup"), kNoObject);
  EXPECT_FALSE(w.check_arm(Arm::Left).collision);
  // The name is free again.
  const ObjectId again = w.add_object("cup", ObjectKind::Movable, cylinder(0.03, 0.1), tcp);
  EXPECT_EQ(w.find_object("cup"), again);
  EXPECT_TRUE(w.check_arm(Arm::Left).collision);
}

TEST_F(CollisionWorldTest, AllObjectsListsMovableFirst) {
  CollisionWorld w = make_world();
  w.set_arm(Arm::Left, left_above_table());
  const Pose tcp = w.tcp_pose(Arm::Left);
  Pose beside = tcp;
  beside.translation().z() += 0.04;
  // The obstacle is added first (smaller id), yet names() lists the movable objects before it.
  w.add_object("post", ObjectKind::Obstacle, box(0.02, 0.02, 0.02), beside);
  // Wider than the open fingers' 5 cm gap, so both touch the fingers.
  w.add_object("b", ObjectKind::Movable, box(0.07, 0.07, 0.02), tcp);
  w.add_object("a", ObjectKind::Movable, box(0.08, 0.08, 0.01), tcp);
  w.add_object("far", ObjectKind::Movable, box(0.02, 0.02, 0.02), at(0.3, -0.4, kTop + 0.05));
  const CollisionReport all = w.check_arm(Arm::Left, QueryMode::AllObjects);
  EXPECT_EQ(w.names(all), (Names{"b", "a", "post"}));  // movable by id, then obstacles
  const CollisionReport first = w.check_arm(Arm::Left, QueryMode::FirstHit);
  EXPECT_TRUE(first.collision);
  EXPECT_EQ(first.movable.size() + first.obstacles.size(), 1u);
}

TEST_F(CollisionWorldTest, HeldObjectMovesWithTheGripperAndIsChecked) {
  CollisionWorld w = make_world();
  add_table(w);
  w.set_arm(Arm::Left, left_above_table());
  const Pose tcp = w.tcp_pose(Arm::Left);
  ASSERT_LT(tcp.linear().col(2).z(), -0.9);  // pointing down
  // A 16 cm bar between the fingers, from inside the hand to 11 cm below the TCP.
  Pose bar_pose = tcp;
  bar_pose.translation() += tcp.linear().col(2) * 0.03;
  const ObjectId bar = w.add_object("bar", ObjectKind::Movable, box(0.02, 0.02, 0.16), bar_pose);
  EXPECT_EQ(w.names(w.check_arm(Arm::Left, QueryMode::AllObjects)), Names{"bar"});  // in the fingers

  w.attach(bar, Arm::Left);
  EXPECT_EQ(w.holder(bar), Arm::Left);
  EXPECT_EQ(w.held_objects(Arm::Left), std::vector<ObjectId>{bar});
  EXPECT_FALSE(w.robot_in_collision());  // its own gripper is not a collision

  // Something under the bar's lower end, well below the fingers: the held bar hits it, the arm does not.
  const Eigen::Vector3d low_end = tcp.translation() + tcp.linear().col(2) * 0.10;
  const ObjectId box_below = w.add_object("block", ObjectKind::Movable, box(0.04, 0.04, 0.04),
                                          at(low_end.x(), low_end.y(), low_end.z()));
  EXPECT_EQ(w.names(w.check_arm(Arm::Left, QueryMode::AllObjects)), Names{"block"});
  EXPECT_FALSE(w.check_arm(Arm::Left, QueryMode::AllObjects, /*with_held=*/false).collision);
  // The object-placement view of the same contact.
  EXPECT_EQ(w.names(w.check_object(bar)), Names{"block"});
  EXPECT_EQ(w.names(w.check_object(box_below)), Names{"bar"});

  // Moving the arm carries the bar along (and away from the block).
  w.set_arm(Arm::Left, left_above_table_2());
  const Pose moved = w.object_pose(bar);
  EXPECT_GT((moved.translation() - bar_pose.translation()).norm(), 0.1);
  EXPECT_TRUE(moved.isApprox(w.tcp_pose(Arm::Left) * (tcp.inverse() * bar_pose), 1e-9));
  EXPECT_FALSE(w.robot_in_collision());

  // Released where it is: a free object again, reaching into the hand.
  w.detach(bar);
  EXPECT_FALSE(w.holder(bar).has_value());
  EXPECT_EQ(w.names(w.check_arm(Arm::Left, QueryMode::AllObjects)), Names{"bar"});
}

TEST_F(CollisionWorldTest, HeldObjectAgainstTheOtherArm) {
  CollisionWorld w = make_world();
  // Put an object where the right arm's shoulder is, attach it to the left gripper through a long grasp
  // offset: the held object then collides with the robot (not with its own gripper).
  std::vector<Pose> poses;
  geometry::link_poses(w.model(), w.robot_state(), poses);
  const Pose right_link_2 = poses[link("yumi_link_2_r")];
  const ObjectId obj = w.add_object("ball", ObjectKind::Movable,
                                    {geometry::PlacedShape{Shape{Shape::Kind::Sphere, {0.03, 0, 0}}, Pose::Identity()}},
                                    right_link_2);
  w.attach(obj, Arm::Left);  // grasp = wherever it is now relative to the left TCP
  const CollisionReport r = w.check_arm(Arm::Left, QueryMode::AllObjects);
  EXPECT_TRUE(r.robot);
  EXPECT_EQ(r.robot_link_a, -1);  // a held object
  EXPECT_FALSE(w.check_arm(Arm::Left, QueryMode::AllObjects, /*with_held=*/false).collision);
  // The right arm alone sees the left arm's held object as an obstacle.
  EXPECT_TRUE(w.check_arm(Arm::Right).robot);
}

TEST_F(CollisionWorldTest, ObjectPlacementQueries) {
  CollisionWorld w = make_world();
  add_table(w);
  // Resting on the table (touching its top) and touching each other is not a collision.
  const ObjectId a = w.add_object("A", ObjectKind::Movable, box(0.04, 0.04, 0.1), at(0.45, 0.0, kTop + 0.05));
  const ObjectId b = w.add_object("B", ObjectKind::Movable, box(0.04, 0.04, 0.1), at(0.45, 0.04, kTop + 0.05));
  EXPECT_FALSE(w.check_object(a).collision);
  EXPECT_FALSE(w.check_object(b).collision);

  // Hypothetical placements of B: overlapping A, sunk into the table, free elsewhere.
  EXPECT_EQ(w.names(w.check_object_at(b, at(0.46, 0.01, kTop + 0.05))), Names{"A"});
  EXPECT_EQ(w.names(w.check_object_at(b, at(0.60, 0.2, kTop + 0.03))), Names{"table"});
  const CollisionReport both = w.check_object_at(b, at(0.45, 0.02, kTop + 0.03));
  EXPECT_EQ(w.names(both), (Names{"A", "table"}));
  EXPECT_FALSE(w.check_object_at(b, at(0.60, 0.2, kTop + 0.05)).collision);
  EXPECT_TRUE(w.object_pose(b).isApprox(at(0.45, 0.04, kTop + 0.05)));  // left where it was

  // With the robot: a placement inside the left gripper.
  w.set_arm(Arm::Left, left_above_table());
  const Pose tcp = w.tcp_pose(Arm::Left);
  EXPECT_FALSE(w.check_object_at(b, tcp).collision);  // objects only
  const CollisionReport with_robot = w.check_object_at(b, tcp, QueryMode::AllObjects, /*with_robot=*/true);
  EXPECT_TRUE(with_robot.robot);
}

TEST_F(CollisionWorldTest, CopiesAreIndependent) {
  CollisionWorld w = make_world();
  add_table(w);
  CollisionWorld copy = w;
  copy.set_arm(Arm::Left, left_below_table());
  EXPECT_TRUE(copy.robot_in_collision());
  EXPECT_FALSE(w.robot_in_collision());
  copy.remove_object(copy.find_object("table"));
  EXPECT_FALSE(copy.robot_in_collision());
  EXPECT_EQ(w.object_count(), 1);
}

TEST_F(CollisionWorldTest, MinimumDistanceAndPadding) {
  CollisionWorld w = make_world();
  w.set_arm(Arm::Left, left_above_table());
  const Eigen::Vector3d tcp = w.tcp_pose(Arm::Left).translation();
  RobotQuery left = RobotQuery::only_arm(Arm::Left);
  left.robot = false;  // against the world only
  const double clear = w.min_distance(left, 1.0);
  EXPECT_GT(clear, 0.0);
  // A small ball 10 cm below the TCP: the distance drops to it (the fingertips end about 2 cm below the TCP).
  const ObjectId ball = w.add_object(
      "ball", ObjectKind::Obstacle,
      {geometry::PlacedShape{Shape{Shape::Kind::Sphere, {0.01, 0, 0}}, Pose::Identity()}}, at(tcp.x(), tcp.y(), tcp.z() - 0.1));
  const double d = w.min_distance(left, 1.0);
  EXPECT_GT(d, 0.05);
  EXPECT_LT(d, 0.1);
  EXPECT_FALSE(w.check_arm(Arm::Left).collision);
  // Into the gripper body (4 cm from the TCP towards the flange): touching.
  const Eigen::Vector3d in_hand = tcp - 0.04 * w.tcp_pose(Arm::Left).linear().col(2);
  w.set_object_pose(ball, at(in_hand.x(), in_hand.y(), in_hand.z()));
  EXPECT_TRUE(w.check_arm(Arm::Left).collision);
  EXPECT_EQ(w.min_distance(left, 1.0), 0.0);
  EXPECT_EQ(w.min_distance(left, 0.001), 0.0);
  // Far away: the cap comes back.
  w.set_object_pose(ball, at(tcp.x(), tcp.y(), tcp.z() - 0.1));
  EXPECT_EQ(w.min_distance(left, 0.01), 0.01);

  // A query margin larger than the clearance turns it into a collision with that object; a smaller one not.
  // (The clearance with the robot included also counts the other arm, which the margin applies to.)
  const double d_all = w.min_distance(RobotQuery::only_arm(Arm::Left), 1.0);
  EXPECT_LE(d_all, d);
  EXPECT_FALSE(w.check_arm(Arm::Left, QueryMode::FirstHit, true, d_all - 0.002).collision);
  EXPECT_EQ(w.names(w.check_arm(Arm::Left, QueryMode::AllObjects, true, d + 0.005)), Names{"ball"});

  // Padding the robot links by more than that distance turns it into a collision.
  CollisionWorld padded = make_world(d + 0.01);
  padded.set_arm(Arm::Left, left_above_table());
  padded.add_object("ball", ObjectKind::Obstacle,
                    {geometry::PlacedShape{Shape{Shape::Kind::Sphere, {0.01, 0, 0}}, Pose::Identity()}},
                    at(tcp.x(), tcp.y(), tcp.z() - 0.1));
  EXPECT_EQ(padded.names(padded.check_arm(Arm::Left, QueryMode::AllObjects)), Names{"ball"});
}

TEST_F(CollisionWorldTest, MarginIsNotAppliedWithinAnArm) {
  // At the model's home the wrist (yumi_link_5) is about 1 mm from its own gripper and the arms are far apart:
  // a 5 mm margin still finds nothing, because it applies to objects and the other arm only.
  CollisionWorld w = make_world();
  w.set_robot_state(yumi_home_state());
  EXPECT_GT(w.min_distance(RobotQuery::only_arm(Arm::Left), 1.0), 0.02);
  EXPECT_FALSE(w.check_arm(Arm::Left, QueryMode::FirstHit, true, 0.005).collision);
  EXPECT_FALSE(w.check_robot([] {
                  RobotQuery q;
                  q.margin = 0.005;
                  return q;
                }())
                   .collision);
}

TEST_F(CollisionWorldTest, BadInputIsRejected) {
  CollisionWorld w = make_world();
  w.add_object("x", ObjectKind::Movable, box(0.1, 0.1, 0.1), at(0.4, 0, 0.05));
  EXPECT_THROW(w.add_object("x", ObjectKind::Movable, box(0.1, 0.1, 0.1), at(0.4, 0, 0.05)), InputError);
  EXPECT_THROW(w.add_object("y", ObjectKind::Movable, {}, at(0.4, 0, 0.05)), InputError);
  EXPECT_THROW(w.add_object("", ObjectKind::Movable, box(0.1, 0.1, 0.1), at(0.4, 0, 0.05)), InputError);
  EXPECT_THROW(w.object_name(42), std::invalid_argument);
  const ObjectId wall = w.add_object("wall", ObjectKind::Obstacle, box(0.1, 0.1, 0.1), at(0.4, 0.3, 0.05));
  EXPECT_THROW(w.attach(wall, Arm::Left), std::invalid_argument);
}

}  // namespace
}  // namespace htamp::collision::testing
