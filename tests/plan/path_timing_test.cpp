// The one time parameterization of planned paths (plan/path_timing.h): it starts and ends on the
// waypoints, keeps every joint within its speed limit, follows the straight segments between waypoints,
// and holds a single waypoint for the minimum duration.
#include "plan/path_timing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace htamp::plan {
namespace {

using Rows = std::vector<std::vector<double>>;

double max_speed(const PlanStep& s) {
  double v = 0;
  for (size_t i = 1; i < s.times.size(); ++i)
    for (size_t k = 0; k < s.positions[i].size(); ++k)
      v = std::max(v, std::abs(s.positions[i][k] - s.positions[i - 1][k]) / (s.times[i] - s.times[i - 1]));
  return v;
}

TEST(PathTiming, EndsOnTheWaypointsWithinTheSpeedLimit) {
  const Rows path = {{0, 0, 0, 0, 0, 0, 0}, {0.8, -0.4, 0, 0, 0, 0, 0.2}, {0.8, 0.6, 0.1, 0, 0, 0, 0.2}};
  PathTimingLimits limits;
  limits.max_joint_speed = 0.5;
  const PlanStep s = timed_trajectory(PlanArm::Right, path, limits);
  ASSERT_EQ(s.kind, StepKind::Trajectory);
  EXPECT_EQ(s.arm, PlanArm::Right);
  EXPECT_EQ(s.positions.front(), path.front());
  EXPECT_EQ(s.positions.back(), path.back());
  EXPECT_EQ(s.times.front(), 0.0);
  for (size_t i = 1; i < s.times.size(); ++i) ASSERT_GT(s.times[i], s.times[i - 1]);
  // Linear interpolation between rows samples the smoothstep profile: a little slack above the limit.
  EXPECT_LE(max_speed(s), 1.02 * limits.max_joint_speed);
  EXPECT_GE(max_speed(s), 0.8 * limits.max_joint_speed);  // and it does not crawl
  // Joint 1 first goes down to -0.4, then up: every row lies on one of the two straight segments.
  for (const auto& q : s.positions) {
    const bool first = std::abs(q[1] + 0.5 * q[0]) < 1e-9 && std::abs(q[2]) < 1e-9;
    const bool second = std::abs(q[0] - 0.8) < 1e-9 && std::abs(q[6] - 0.2) < 1e-9 &&
                        std::abs(q[2] - 0.1 * (q[1] + 0.4)) < 1e-9;
    EXPECT_TRUE(first || second) << q[0] << " " << q[1] << " " << q[2];
  }
}

TEST(PathTiming, ASinglePointIsAHoldOfTheMinimumDuration) {
  PathTimingLimits limits;
  limits.min_duration = 0.3;
  const PlanStep s = timed_trajectory(PlanArm::Left, {{0.1, 0, 0, 0, 0, 0, 0}, {0.1, 0, 0, 0, 0, 0, 0}}, limits);
  ASSERT_EQ(s.times.size(), 2u);
  EXPECT_DOUBLE_EQ(s.times.back(), 0.3);
  EXPECT_EQ(s.positions.front(), s.positions.back());
  EXPECT_TRUE(timed_trajectory(PlanArm::Left, {}).times.empty());
}

}  // namespace
}  // namespace htamp::plan
