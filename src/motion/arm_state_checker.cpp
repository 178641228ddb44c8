#include "motion/arm_state_checker.h"

#include <algorithm>
#include <cmath>

namespace htamp::motion {

ArmStateChecker::ArmStateChecker(collision::CollisionWorld& world, Arm arm, double clearance)
    : world_(&world),
      arm_(arm),
      lower_(world.model().arm(arm).lower),
      upper_(world.model().arm(arm).upper),
      gripper_(world.robot_state().gripper[geometry::arm_index(arm)]),
      clearance_(clearance) {}

void ArmStateChecker::relax_clearance_near(const ArmConfig& a, const ArmConfig& b, double radius) {
  relaxed_[0] = a;
  relaxed_[1] = b;
  relax_radius_ = radius;
  const geometry::ArmConfig keep = world_->robot_state().q(arm_);
  for (int i = 0; i < 2; ++i) {
    world_->set_arm(arm_, relaxed_[i], gripper_);
    relaxed_clearance_[i] = 0.9 * world_->min_distance(collision::RobotQuery::only_arm(arm_), clearance_);
  }
  world_->set_arm(arm_, keep, gripper_);
}

double ArmStateChecker::held_tilt() const {
  double worst = 0;
  for (collision::ObjectId id : held_)
    worst = std::max(worst, std::acos(std::clamp(world_->object_pose(id).linear()(2, 2), -1.0, 1.0)));
  return worst;
}

void ArmStateChecker::limit_held_tilt(double max_tilt, const ArmConfig& a, const ArmConfig& b) {
  max_held_tilt_ = -1;
  held_ = world_->held_objects(arm_);
  if (held_.empty()) return;
  const geometry::ArmConfig keep = world_->robot_state().q(arm_);
  double limit = max_tilt;
  for (const ArmConfig* q : {&a, &b}) {
    world_->set_arm(arm_, *q, gripper_);
    limit = std::max(limit, held_tilt());
  }
  world_->set_arm(arm_, keep, gripper_);
  max_held_tilt_ = limit;
}

bool ArmStateChecker::valid(const ArmConfig& q) {
  ++checks_;
  if ((q.array() < lower_.array()).any() || (q.array() > upper_.array()).any()) return false;
  world_->set_arm(arm_, q, gripper_);
  if (max_held_tilt_ >= 0 && held_tilt() > max_held_tilt_) {
    ++tilt_rejections_;
    return false;
  }
  double clearance = clearance_;
  for (int i = 0; i < 2 && relax_radius_ >= 0; ++i)
    if ((q - relaxed_[i]).cwiseAbs().maxCoeff() <= relax_radius_) clearance = std::min(clearance, relaxed_clearance_[i]);
  const collision::CollisionReport r = world_->check_arm(arm_, collision::QueryMode::FirstHit, true, clearance);
  if (!r.collision) return true;
  for (collision::ObjectId id : r.movable) ++object_hits_[id];
  for (collision::ObjectId id : r.obstacles) ++object_hits_[id];
  if (r.robot) ++robot_hits_;
  return false;
}

}  // namespace htamp::motion
