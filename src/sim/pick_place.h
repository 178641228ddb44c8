// The scripted pick-and-place: one arm moves one object from where it stands to a goal region on the table,
// in the classic phases (pre-grasp, approach, close, lift, transfer, place, open, retreat), emitted as a
// hybrid plan. It is the executor's first real client and the README demo; its scene is seeded so a
// benchmark can run it over many object poses.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/robot_model.h"
#include "scene/problem.h"
#include "sim/plan.h"

namespace htamp::sim {

struct PickPlaceScene {
  scene::Problem problem;      // object "a" on the table, a bystander "b", region "goal"; goal (on-region a goal)
  std::string object = "a";
  std::string goal_region = "goal";
  geometry::Arm arm = geometry::Arm::Right;
};

// The object's pose is drawn from the seed (x, y on the right half of the workspace, any yaw in +-35 deg);
// the table is the robot model's.
PickPlaceScene make_pick_place_scene(uint64_t seed);

// Plans the free (not Cartesian) motions between two configurations of one arm; returns the waypoints
// from start to goal, or nullopt when it finds none. `held` names the object the arm carries ("" if none).
using JointMotionPlanner = std::function<std::optional<std::vector<geometry::ArmConfig>>(
    geometry::Arm arm, const geometry::ArmConfig& start, const geometry::ArmConfig& goal, const std::string& held)>;

struct PickPlaceOptions {
  uint64_t seed = 0;            // IK restarts (and the motion planner, through the callback)
  double lift = 0.10;           // m the object is raised before the transfer
  double cartesian_step = 0.005;  // m between IK waypoints of straight TCP lines
  double free_joint_speed = 0.8;  // rad/s for free motions
  double slow_joint_speed = 0.35; // rad/s for approach, lift, place and retreat
  double place_clearance = 0.003; // m above the surface where the object is released
  // Free motions (start -> pre-grasp, lift -> pre-place). Null: a straight line in joint space through the
  // home posture (scaffolding; fine on an empty table).
  JointMotionPlanner motion_planner;
};

struct PickPlaceScript {
  bool ok = false;
  std::string message;          // why not, when !ok
  HybridPlan plan;
  std::string grasp;            // name of the grasp used
};

PickPlaceScript script_pick_place(const scene::Problem& problem, const std::string& object,
                                  const std::string& region, geometry::Arm arm, const geometry::RobotModel& robot,
                                  const PickPlaceOptions& options);

}  // namespace htamp::sim
