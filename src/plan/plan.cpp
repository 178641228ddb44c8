#include "plan/plan.h"

namespace htamp::plan {

const char* plan_arm_name(PlanArm arm) {
  switch (arm) {
    case PlanArm::Left: return "left";
    case PlanArm::Right: return "right";
    case PlanArm::Both: return "both";
  }
  return "?";
}

PlanStep gripper_step(PlanArm arm, GripperCommand cmd, std::optional<double> opening, double duration) {
  PlanStep s;
  s.kind = StepKind::Gripper;
  s.arm = arm;
  s.command = cmd;
  s.opening = opening;
  s.duration = duration;
  return s;
}

double HybridPlan::duration() const {
  double total = 0.0;
  for (const PlanStep& s : steps) total += s.end_time();
  return total;
}

}  // namespace htamp::plan
