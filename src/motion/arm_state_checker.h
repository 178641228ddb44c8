// Validity of one arm's configuration over a CollisionWorld: within joint limits and collision-free
// (against obstacles, objects, the other arm and the body; with what the arm holds). Counts its checks and
// which objects it found in the way, so a failed query can say what blocked it.
#pragma once

#include <map>
#include <vector>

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
  // What the arm holds keeps its vertical axis within this angle (rad) of the world's vertical, or within
  // the tilt it has at a or at b if that is larger: a part carried upside down slips in a friction grasp.
  void limit_held_tilt(double max_tilt, const ArmConfig& a, const ArmConfig& b);

  Arm arm() const { return arm_; }
  long checks() const { return checks_; }
  // Collisions found, per object (movable and obstacles), and against the robot itself.
  const std::map<collision::ObjectId, int>& object_hits() const { return object_hits_; }
  int robot_hits() const { return robot_hits_; }
  long tilt_rejections() const { return tilt_rejections_; }

 private:
  collision::CollisionWorld* world_;
  Arm arm_;
  ArmConfig lower_, upper_;
  double gripper_;
  double clearance_;
  ArmConfig relaxed_[2];
  double relaxed_clearance_[2] = {0, 0};
  double relax_radius_ = -1;
  double max_held_tilt_ = -1;  // < 0: no limit
  std::vector<collision::ObjectId> held_;  // what the arm holds (read once: checks must not allocate)
  long tilt_rejections_ = 0;
  double held_tilt() const;    // the largest tilt of what the arm holds at the world's current state
  long checks_ = 0;
  std::map<collision::ObjectId, int> object_hits_;
  int robot_hits_ = 0;
};

}  // namespace htamp::motion
