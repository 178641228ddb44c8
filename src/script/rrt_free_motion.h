// The scripted pick-and-place's free motions planned by RRT-Connect (src/motion) in a collision world of
// the problem (scene/collision_scene.h): the table and fixed objects as obstacles, the movable objects to
// avoid, the carried object attached to the hand.
#pragma once

#include <cstdint>
#include <memory>

#include "scene/collision_scene.h"
#include "script/pick_place.h"

namespace htamp::script {

class RrtFreeMotion : public FreeMotionPlanner {
 public:
  // The robot model must outlive this. Every query uses its own seed derived from `seed`.
  RrtFreeMotion(const scene::Problem& problem, const geometry::RobotModel& robot, uint64_t seed,
                double time_budget = 2.0);
  ~RrtFreeMotion() override;

  std::optional<std::vector<geometry::ArmConfig>> plan(geometry::Arm arm, const geometry::ArmConfig& start,
                                                       const geometry::ArmConfig& goal) override;
  std::optional<std::vector<geometry::ArmConfig>> plan_holding(geometry::Arm arm, const geometry::ArmConfig& start,
                                                               const geometry::ArmConfig& goal,
                                                               const std::string& object,
                                                               const geometry::Pose& tcp_T_object) override;
  void object_placed(const std::string& object, const geometry::Pose& world_T_object) override;

  const std::string& last_failure() const { return last_failure_; }

 private:
  scene::CollisionScene scene_;  // the problem's collision world (scene/collision_scene.h)
  uint64_t seed_;
  int queries_ = 0;
  double budget_;
  std::string last_failure_;
};

}  // namespace htamp::script
