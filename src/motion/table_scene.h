// Seeded table-top scenes and collision-free arm configurations above them, for the motion demo, the
// benchmarks and the tests. Not a problem generator (that is the scene layer's job): just objects in the way.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/random.h"
#include "collision/collision_world.h"

namespace htamp::motion {

struct TableSceneParams {
  int objects = 20;
  uint64_t seed = 0;
  // Where object centres go (world x, y): the both-arm workspace of geometry/yumi_constants.h and a little
  // more on each side.
  double x_min = 0.24, x_max = 0.56, y_min = -0.42, y_max = 0.42;
  double min_gap = 0.01;  // m between the objects' bounding circles
};

struct TableScene {
  collision::ObjectId table = collision::kNoObject;
  std::vector<collision::ObjectId> objects;  // movable boxes and cylinders named obj_00, obj_01, ...
};

// Adds the table of mjcf/yumi.xml (an obstacle named "table": top at z = 0.1, x 0.16..0.76, y -0.5..0.5) and up
// to params.objects upright boxes (3-5 cm) and cylinders (radius 1.5-2.5 cm), 6-14 cm tall, standing on it,
// none closer than min_gap. Deterministic in the seed.
TableScene add_table_scene(collision::CollisionWorld& world, const TableSceneParams& params);

// The objects on the arm's side of the table or in the middle: y >= -far_side for the left arm, y <= far_side
// for the right (geometry/yumi_constants.h: both arms reach |y| <= 0.3; each alone reaches 0.45 on its side).
std::vector<collision::ObjectId> objects_on_arm_side(const collision::CollisionWorld& world, geometry::Arm arm,
                                                     const std::vector<collision::ObjectId>& objects,
                                                     double far_side = 0.25);

// A collision-free configuration with the gripper pointing straight down a few centimetres above one of the
// given objects (a top pre-grasp, at a random yaw), found by IK with a collision-free acceptance test; other
// objects are tried when one has none. The arm's current configuration is the preferred IK seed. Leaves the
// world's arm where it was. Deterministic in rng.
std::optional<geometry::ArmConfig> sample_pregrasp_config(collision::CollisionWorld& world, geometry::Arm arm,
                                                          const std::vector<collision::ObjectId>& objects,
                                                          Random& rng, int tries = 20);

}  // namespace htamp::motion
