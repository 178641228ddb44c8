#include "script/rrt_free_motion.h"

#include "core/error.h"
#include "motion/arm_motion_planner.h"

namespace htamp::script {

using geometry::Arm;
using geometry::ArmConfig;
using geometry::Pose;

RrtFreeMotion::RrtFreeMotion(const scene::Problem& problem, const geometry::RobotModel& robot, uint64_t seed,
                             double time_budget)
    : scene_(scene::make_collision_scene(robot, problem)), seed_(seed), budget_(time_budget) {}

RrtFreeMotion::~RrtFreeMotion() = default;

std::optional<std::vector<ArmConfig>> RrtFreeMotion::plan(Arm arm, const ArmConfig& start, const ArmConfig& goal) {
  motion::ArmMotionPlanner planner(scene_.world);
  motion::MotionQuery q;
  q.arm = arm;
  q.start = start;
  q.goal = goal;
  q.seed = seed_ * 1000 + static_cast<uint64_t>(queries_++);
  q.time_budget = budget_;
  const motion::MotionPlan p = planner.plan(q);
  if (!p.ok()) {
    last_failure_ = std::string(motion::motion_status_name(p.status)) + ": " + p.message;
    return std::nullopt;
  }
  // The arm ends where the plan ends: the next query starts from there.
  scene_.world.set_arm(arm, goal);
  return p.path;
}

std::optional<std::vector<ArmConfig>> RrtFreeMotion::plan_holding(Arm arm, const ArmConfig& start,
                                                                  const ArmConfig& goal, const std::string& object,
                                                                  const Pose& tcp_T_object) {
  const collision::ObjectId id = scene_.world.find_object(object);
  if (id == collision::kNoObject) throw InputError("motion planning: unknown object '" + object + "'");
  scene_.world.set_arm(arm, start);
  scene_.world.attach(id, arm, tcp_T_object);
  auto path = plan(arm, start, goal);
  return path;
}

void RrtFreeMotion::object_placed(const std::string& object, const Pose& world_T_object) {
  const collision::ObjectId id = scene_.world.find_object(object);
  if (id == collision::kNoObject) return;
  if (scene_.world.holder(id)) scene_.world.detach(id);
  scene_.world.set_object_pose(id, world_T_object);
}

}  // namespace htamp::script
