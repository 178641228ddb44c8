// The allowed-collision matrix computed from the model: joint neighbours and gripper parts are allowed,
// links that can really meet are checked, and the home postures are collision-free under it.
#include "yumi_fixture.h"

namespace htamp::collision::testing {
namespace {

class AllowedCollisionsTest : public YumiTest {};

TEST_F(AllowedCollisionsTest, NeighboursAndGripperPartsAreAllowed) {
  const AllowedCollisions& acm = *allowed_;
  EXPECT_TRUE(acm.allowed(link("yumi_body"), link("yumi_link_1_l")));
  EXPECT_TRUE(acm.allowed(link("yumi_link_1_l"), link("yumi_link_2_l")));
  EXPECT_TRUE(acm.allowed(link("yumi_link_7_r"), link("yumi_flange_r")));  // joint 6 between them
  EXPECT_TRUE(acm.allowed(link("gripper_l_finger_l"), link("gripper_l_finger_r")));
  EXPECT_TRUE(acm.allowed(link("yumi_flange_l"), link("gripper_l_finger_r")));
}

TEST_F(AllowedCollisionsTest, PairsThatCanMeetAreChecked) {
  const AllowedCollisions& acm = *allowed_;
  EXPECT_FALSE(acm.allowed(link("yumi_link_2_l"), link("yumi_link_2_r")));
  EXPECT_FALSE(acm.allowed(link("gripper_l_finger_l"), link("gripper_r_finger_l")));
  EXPECT_FALSE(acm.allowed(link("yumi_body"), link("yumi_flange_l")));
  EXPECT_FALSE(acm.allowed(link("yumi_link_1_l"), link("yumi_link_4_l")));
  EXPECT_FALSE(acm.allowed(link("yumi_link_3_r"), link("yumi_flange_r")));
}

TEST_F(AllowedCollisionsTest, StructuralIsASubsetAndGripperLinksAreFound) {
  const AllowedCollisions structural = structural_allowed_collisions(model());
  for (int a = 0; a < structural.size(); ++a)
    for (int b = 0; b < structural.size(); ++b)
      if (structural.allowed(a, b)) {
        EXPECT_TRUE(allowed_->allowed(a, b));
      }
  const std::vector<int> g = gripper_links(model(), Arm::Right);
  for (const char* name : {"yumi_flange_r", "yumi_tcp_r", "gripper_r_finger_r", "gripper_r_finger_l"})
    EXPECT_NE(std::find(g.begin(), g.end(), link(name)), g.end()) << name;
  EXPECT_EQ(std::find(g.begin(), g.end(), link("yumi_link_7_r")), g.end());
}

TEST_F(AllowedCollisionsTest, DeterministicInTheSeed) {
  AllowedCollisionOptions o;
  o.samples = 200;
  const AllowedCollisions a = compute_allowed_collisions(model(), o), b = compute_allowed_collisions(model(), o);
  for (int i = 0; i < a.size(); ++i)
    for (int k = 0; k < a.size(); ++k) EXPECT_EQ(a.allowed(i, k), b.allowed(i, k));
}

TEST_F(AllowedCollisionsTest, HomePosturesAreFree) {
  CollisionWorld w = make_world();
  EXPECT_TRUE(w.robot_contacts().empty());
  EXPECT_FALSE(w.robot_in_collision());
  w.set_robot_state(yumi_home_state());
  EXPECT_TRUE(w.robot_contacts().empty());
  EXPECT_FALSE(w.robot_in_collision());
}

}  // namespace
}  // namespace htamp::collision::testing
