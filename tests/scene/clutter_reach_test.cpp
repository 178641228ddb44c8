// IK and collision proofs for the clutter scenes (clutter.h): the red target has no collision-free side
// grasp for either arm at the start, and one once its ring of blockers is moved; the far-left objects are
// reachable by the left arm only and the far-right ones by the right arm only. Fast: two scenes; heavy:
// the whole acceptance sweep (N = 15, 20, ..., 40, seeds 0..4).
#include <gtest/gtest.h>

#include <algorithm>

#include "scene/clutter.h"
#include "scene_fixture.h"

namespace htamp::scene {
namespace {

using geometry::Arm;
using namespace testing;

ClutterScene make(int n, uint64_t seed) {
  ClutterParams params;
  params.objects = n;
  params.seed = seed;
  return generate_clutter(params);
}

void prove_clutter(int n, uint64_t seed) {
  SCOPED_TRACE("N = " + std::to_string(n) + ", seed " + std::to_string(seed));
  const ClutterScene s = make(n, seed);
  const Problem& p = s.problem;
  const MovableObject& target = *p.find_movable(s.target);
  const std::vector<Grasp> grasps = object_grasps(p, target);
  CollisionScene scene = make_collision_scene(yumi(), p);
  EXPECT_FALSE(scene.world.robot_in_collision()) << "the robot's start posture touches something";
  // At the start: both arms reach the target kinematically, but every such grasp collides.
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const auto reach = check_grasps(scene, ik(arm), target, grasps);
    EXPECT_TRUE(any_kinematic(reach)) << arm_name(arm) << " does not even reach the target";
    EXPECT_FALSE(any_collision_free(reach)) << arm_name(arm) << " can grasp the target at the start";
    const auto blocking = all_blocking(reach);
    const bool ring_blocks = std::any_of(blocking.begin(), blocking.end(), [&](const std::string& b) {
      return std::find(s.ring.begin(), s.ring.end(), b) != s.ring.end();
    });
    EXPECT_TRUE(ring_blocks) << "blocked by: " << join(blocking);
  }
  // Moving the ring blockers that stand in the corridor frees a grasp for at least one arm.
  for (const std::string& b : s.corridor_ring) scene.world.remove_object(scene.id(b));
  bool freed = false;
  for (Arm arm : {Arm::Left, Arm::Right}) freed = freed || any_collision_free(check_grasps(scene, ik(arm), target, grasps));
  EXPECT_TRUE(freed) << "still not graspable after moving " << join(s.corridor_ring);
  // One-arm objects (where they stand at the start; kinematics only).
  CollisionScene start = make_collision_scene(yumi(), p);
  for (const auto& [names, reaches, misses] :
       {std::tuple{&s.left_only, Arm::Left, Arm::Right}, std::tuple{&s.right_only, Arm::Right, Arm::Left}}) {
    for (const std::string& name : *names) {
      const MovableObject& o = *p.find_movable(name);
      const std::vector<Grasp> og = object_grasps(p, o);
      EXPECT_TRUE(any_kinematic(check_grasps(start, ik(reaches), o, og))) << arm_name(reaches) << " does not reach " << name;
      EXPECT_FALSE(any_kinematic(check_grasps(start, ik(misses), o, og))) << arm_name(misses) << " reaches " << name;
    }
  }
}

TEST(ClutterReach, FifteenObjects) { prove_clutter(15, 0); }
TEST(ClutterReach, FortyObjects) { prove_clutter(40, 1); }

TEST(ClutterReachHeavy, AcceptanceSweep) {
  for (int n = 15; n <= 40; n += 5)
    for (uint64_t seed = 0; seed < 5; ++seed) prove_clutter(n, seed);
}

}  // namespace
}  // namespace htamp::scene
