// Validity of one arm's configuration over a CollisionWorld: within joint limits and collision-free
// (against obstacles, objects, the other arm and the body; with what the arm holds). Counts its checks and
// which objects it found in the way, so a failed query can say what blocked it.
#pragma once

#include <map>

#include "collision/collision_world.h"

namespace htamp::motion {

using geometry::Arm;
using geometry::ArmConfig;

class ArmStateChecker {
 public:
  // Uses the arm's current gripper opening in the world. The world's arm is moved by every check: it is
  // scratch while planning (ArmMotionPlanner restores it). clearance: see RobotQuery::margin.
  ArmStateChecker(collision::CollisionWorld& world, Arm arm, double clearance = 0.0);

  bool valid(const ArmConfig& q);
  // Within this max-norm radius (rad) of a and b the clearance required is at most 90% of the clearance a
  // (or b) itself has: so that endpoints that are collision-free but closer than the clearance to something
  // (a pre-grasp next to its object) can still be left and reached, without giving up the margin elsewhere.
  void relax_clearance_near(const ArmConfig& a, const ArmConfig& b, double radius);

  Arm arm() const { return arm_; }
  long checks() const { return checks_; }
  // Collisions found, per object (movable and obstacles), and against the robot itself.
  const std::map<collision::ObjectId, int>& object_hits() const { return object_hits_; }
  int robot_hits() const { return robot_hits_; }

 private:
  collision::CollisionWorld* world_;
  Arm arm_;
  ArmConfig lower_, upper_;
  double gripper_;
  double clearance_;
  ArmConfig relaxed_[2];
  double relaxed_clearance_[2] = {0, 0};
  double relax_radius_ = -1;
  long checks_ = 0;
  std::map<collision::ObjectId, int> object_hits_;
  int robot_hits_ = 0;
};

}  // namespace htamp::motion
