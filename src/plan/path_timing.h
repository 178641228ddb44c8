// Times for a joint-space path so a position-controlled arm can follow it: the whole path is traversed with
// one smooth (smoothstep) progress profile, starting and ending at rest, no joint faster than its limit.
#pragma once

#include <vector>

#include "geometry/types.h"
#include "plan/plan.h"

namespace htamp::plan {

struct PathTimingLimits {
  double max_joint_speed = 0.6;  // rad/s, every joint
  double min_duration = 0.2;     // s, even for tiny motions
  double max_sample_step = 0.02; // rad between the step's rows
};

// A trajectory step for `arm` through `waypoints` (rows of joint values). Consecutive duplicates are
// dropped; a single distinct waypoint gives a hold of min_duration.
PlanStep timed_trajectory(PlanArm arm, const std::vector<std::vector<double>>& waypoints,
                          const PathTimingLimits& limits = {});
// The same for one arm's path of configurations (a planner's output).
PlanStep timed_path(geometry::Arm arm, const std::vector<geometry::ArmConfig>& path, const PathTimingLimits& limits = {});
// The plan's name of one arm.
constexpr PlanArm plan_arm(geometry::Arm arm) { return arm == geometry::Arm::Left ? PlanArm::Left : PlanArm::Right; }

}  // namespace htamp::plan
