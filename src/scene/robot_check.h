// Checks of a problem that need the robot model: the start configuration within the joint limits and
// collision-free, and which arms reach each movable object (the per-object form of the paper's Acc,
// computed from the model). `htamp check` runs them.
#pragma once

#include <string>
#include <vector>

#include "geometry/robot_model.h"
#include "scene/problem.h"

namespace htamp::scene {

// Throws InputError (at the problem file) when a start joint is outside its limits, or when the robot at
// its start touches itself, the table or an object (naming what).
void validate_robot_start(const geometry::RobotModel& model, const Problem& problem);

struct ObjectReach {
  std::string object;
  bool left = false, right = false;  // some grasp of the object, where it stands, has an IK solution
};

// Kinematic reachability of every movable object (collisions ignored), in problem order. Deterministic.
std::vector<ObjectReach> object_reach(const geometry::RobotModel& model, const Problem& problem, int ik_attempts = 32);

}  // namespace htamp::scene
