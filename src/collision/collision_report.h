// What a collision query found: which objects, and whether robot parts hit each other.
#pragma once

#include <vector>

namespace htamp::collision {

// Handle of an object (movable or fixed obstacle) in a CollisionWorld. Stable while the object exists;
// the id of a removed object may be reused by a later add_object.
using ObjectId = int;
constexpr ObjectId kNoObject = -1;

struct CollisionReport {
  bool collision = false;
  // Objects in contact with what was checked, ascending ids. With QueryMode::FirstHit at most one entry
  // in total; with QueryMode::AllObjects every object in contact.
  std::vector<ObjectId> movable;    // movable objects (those HTAMP can move out of the way)
  std::vector<ObjectId> obstacles;  // fixed obstacles: table, tray walls, shelf boards
  // Robot part against robot part: arm–arm, arm–body, within one arm, or a held object against the robot.
  bool robot = false;
  int robot_link_a = -1, robot_link_b = -1;  // the first such pair (link indices; -1 for a held object)

  void clear() { *this = CollisionReport{}; }
};

// How much a query looks for.
enum class QueryMode {
  FirstHit,    // stop at the first contact: the cheapest yes/no (motion planning, IK acceptance)
  AllObjects,  // find every object in contact (HTAMP's feedback); robot–robot pairs stop at the first
};

}  // namespace htamp::collision
