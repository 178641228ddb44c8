// Time parameterization: rest-to-rest synchronized trapezoids that hit every waypoint and never exceed the
// joint velocity or acceleration limits.
#include <gtest/gtest.h>

#include <stdexcept>

#include "motion/trajectory.h"

namespace htamp::motion {
namespace {

std::vector<ArmConfig> zigzag() {
  ArmConfig a = ArmConfig::Zero(), b, c, d;
  b << 1.0, -0.5, 0.2, 0.0, 2.0, 0.1, -1.0;
  c << 1.0, -0.5, 0.2, 0.0, 2.0, 0.1, -1.0;  // repeated: skipped
  d << 0.9, -0.45, 0.25, 0.01, 1.95, 0.1, -0.99;  // short: a triangular profile
  return {a, b, c, d};
}

JointLimits limits() {
  JointLimits l;
  l.max_velocity << 3.14, 3.14, 3.14, 3.14, 6.98, 6.98, 6.98;
  l.max_acceleration = 4.0 * l.max_velocity;
  return l;
}

TEST(Trajectory, HitsWaypointsAndEndsAtRest) {
  const std::vector<ArmConfig> path = zigzag();
  const ArmTrajectory t = time_parameterize(path, limits());
  ASSERT_EQ(t.segments.size(), 2u);  // the repeated waypoint adds no segment
  ArmConfig q, qd;
  t.sample(0.0, q, &qd);
  EXPECT_TRUE(q.isApprox(path[0]));
  EXPECT_LT(qd.norm(), 1e-12);
  t.sample(t.segments[1].t0, q, &qd);
  EXPECT_TRUE(q.isApprox(path[1], 1e-9));
  EXPECT_LT(qd.norm(), 1e-9);
  t.sample(t.duration(), q, &qd);
  EXPECT_TRUE(q.isApprox(path[3], 1e-9));
  EXPECT_LT(qd.norm(), 1e-9);
  t.sample(t.duration() + 5.0, q);  // clamped
  EXPECT_TRUE(q.isApprox(path[3], 1e-9));
}

TEST(Trajectory, RespectsVelocityAndAccelerationLimits) {
  const JointLimits lim = limits();
  const ArmTrajectory t = time_parameterize(zigzag(), lim);
  const SampledTrajectory s = sample_trajectory(t, 1000.0);
  ASSERT_GT(s.times.size(), 10u);
  EXPECT_DOUBLE_EQ(s.times.back(), t.duration());
  double peak = 0;
  for (size_t i = 0; i < s.times.size(); ++i) {
    ArmConfig q, qd, qdd;
    t.sample(s.times[i], q, &qd, &qdd);
    for (int k = 0; k < geometry::kArmDof; ++k) {
      EXPECT_LE(std::abs(qd[k]), lim.max_velocity[k] * (1 + 1e-9));
      EXPECT_LE(std::abs(qdd[k]), lim.max_acceleration[k] * (1 + 1e-9));
      peak = std::max(peak, std::abs(qd[k]) / lim.max_velocity[k]);
    }
    if (i > 0) {  // finite differences agree with the analytic velocity bound
      const double dt = s.times[i] - s.times[i - 1];
      if (dt > 1e-6) {
        const ArmConfig v = (s.positions[i] - s.positions[i - 1]) / dt;
        EXPECT_LE((v.cwiseAbs().cwiseQuotient(lim.max_velocity)).maxCoeff(), 1.0 + 1e-6);
      }
    }
  }
  EXPECT_GT(peak, 0.99);  // time-optimal per segment: the long segment reaches the limit of some joint
}

TEST(Trajectory, SegmentsStayOnTheStraightLines) {
  const std::vector<ArmConfig> path = zigzag();
  const ArmTrajectory t = time_parameterize(path, limits());
  const TrajectorySegment& seg = t.segments[0];
  for (double u : {0.1, 0.3, 0.5, 0.9}) {
    ArmConfig q;
    t.sample(seg.t0 + u * seg.duration, q);
    // q - a is parallel to b - a, with a fraction in [0, 1].
    const ArmConfig d = path[1] - path[0];
    const double s = (q - path[0]).dot(d) / d.squaredNorm();
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
    EXPECT_LT((q - path[0] - s * d).norm(), 1e-9);
  }
}

TEST(Trajectory, SinglePointAndBadInput) {
  const ArmTrajectory t = time_parameterize({ArmConfig::Constant(0.3)}, limits());
  EXPECT_EQ(t.duration(), 0.0);
  ArmConfig q;
  t.sample(1.0, q);
  EXPECT_TRUE(q.isApprox(ArmConfig::Constant(0.3)));
  EXPECT_EQ(sample_trajectory(t, 100).times.size(), 1u);
  EXPECT_THROW(time_parameterize({}, limits()), std::invalid_argument);
  JointLimits bad = limits();
  bad.max_velocity[2] = 0;
  EXPECT_THROW(time_parameterize(zigzag(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace htamp::motion
