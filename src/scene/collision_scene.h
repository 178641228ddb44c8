// A problem as a collision world (collision layer): the table and fixed objects as obstacles, every movable
// object by its name, the robot at the problem's start. The bridge the proofs, the heuristic's geometric
// reasoning and the scripted pick-and-place share.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "geometry/robot_model.h"
#include "scene/problem.h"

namespace htamp::scene {

struct CollisionScene {
  collision::CollisionWorld world;
  std::map<std::string, collision::ObjectId> ids;  // "table", fixed object names, movable object names

  // Throws InputError for a name the scene does not have.
  collision::ObjectId id(const std::string& name) const;
};

// Collision primitives of objects in their own frames.
std::vector<geometry::PlacedShape> movable_shapes(const MovableObject& object);
std::vector<geometry::PlacedShape> fixed_shapes(const FixedObject& object);
geometry::PlacedShape table_shape(const Table& table, geometry::Pose& world_T_table);

// The problem's start configuration as a whole-robot state.
geometry::RobotState start_state(const Problem& problem);

CollisionScene make_collision_scene(const geometry::RobotModel& model, const Problem& problem,
                                    collision::CollisionWorldOptions options = {});

}  // namespace htamp::scene
