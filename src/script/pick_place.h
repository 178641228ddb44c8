// The scripted pick-and-place: one arm moves one object from where it stands to a goal region on the table,
// in the classic phases (pre-grasp, approach, close, lift, transfer, place, open, retreat), emitted as a
// hybrid plan. It is the executor's first real client and the README demo; its scene is seeded so a
// benchmark can run it over many object poses.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/robot_model.h"
#include "scene/problem.h"
#include "plan/plan.h"

namespace htamp::script {

struct PickPlaceScene {
  scene::Problem problem;      // object "a" on the table, a bystander "b", region "goal"; goal (on-region a goal)
  std::string object = "a";
  std::string goal_region = "goal";
  geometry::Arm arm = geometry::Arm::Right;
};

// The object's pose is drawn from the seed (x, y on the right half of the workspace, any yaw in +-35 deg);
// the table is the robot model's.
PickPlaceScene make_pick_place_scene(uint64_t seed);

// Plans the free (not Cartesian) motions of the script between two configurations of one arm: waypoints
// from start to goal, or nullopt when there is none. The script tells it when an object is put down, so
// later motions avoid it where it now stands.
class FreeMotionPlanner {
 public:
  virtual ~FreeMotionPlanner() = default;
  virtual std::optional<std::vector<geometry::ArmConfig>> plan(geometry::Arm arm, const geometry::ArmConfig& start,
                                                               const geometry::ArmConfig& goal) = 0;
  // The arm carries `object`, held at tcp_T_object.
  virtual std::optional<std::vector<geometry::ArmConfig>> plan_holding(geometry::Arm arm,
                                                                       const geometry::ArmConfig& start,
                                                                       const geometry::ArmConfig& goal,
                                                                       const std::string& object,
                                                                       const geometry::Pose& tcp_T_object) = 0;
  // The object stands at `world_T_object` now, out of any hand (also: put back after a given-up try).
  virtual void object_placed(const std::string& object, const geometry::Pose& world_T_object) = 0;
};

struct PickPlaceOptions {
  uint64_t seed = 0;            // IK restarts (and the motion planner, through the callback)
  double lift = 0.10;           // m the object is raised before the transfer
  double cartesian_step = 0.005;  // m between IK waypoints of straight TCP lines
  double free_joint_speed = 0.8;  // rad/s for free motions
  double slow_joint_speed = 0.35; // rad/s for approach, lift, place and retreat
  double place_clearance = 0.003; // m above the surface where the object is released
  // Free motions (start -> pre-grasp, lift -> pre-place, retreat -> home); borrowed. Null: straight lines
  // in joint space (start -> pre-grasp through the home posture), fine on an empty table.
  FreeMotionPlanner* motion_planner = nullptr;
};

struct PickPlaceScript {
  bool ok = false;
  std::string message;          // why not, when !ok
  plan::HybridPlan plan;
  std::string grasp;            // name of the grasp used
};

PickPlaceScript script_pick_place(const scene::Problem& problem, const std::string& object,
                                  const std::string& region, geometry::Arm arm, const geometry::RobotModel& robot,
                                  const PickPlaceOptions& options);

}  // namespace htamp::script
