// Time parameterization of a joint-space path for execution: every straight segment is traversed with a
// synchronized trapezoidal velocity profile, rest to rest at each waypoint.
//
// Rest-to-rest keeps the robot exactly on the straight segments the motion validator checked (a blended
// profile would cut corners through unchecked space); synchronizing the joints of a segment on one shared
// profile keeps it a straight line in joint space.
#pragma once

#include <vector>

#include "geometry/robot_model.h"

namespace htamp::motion {

using geometry::ArmConfig;

struct JointLimits {
  ArmConfig max_velocity = ArmConfig::Constant(1.0);      // rad/s, > 0
  ArmConfig max_acceleration = ArmConfig::Constant(2.0);  // rad/s^2, > 0
};

// The model's velocity limits times velocity_scale; accelerations reach that speed in ramp_time seconds.
JointLimits joint_limits(const geometry::ArmChain& chain, double velocity_scale = 1.0, double ramp_time = 0.25);

// q(t) = q0 + dq * s(t - t0) where s rises 0 -> 1 with |s'| <= peak_rate and |s''| <= accel.
struct TrajectorySegment {
  double t0 = 0, duration = 0;
  ArmConfig q0 = ArmConfig::Zero(), dq = ArmConfig::Zero();
  double accel = 0;       // 1/s^2, of the normalized progress s
  double accel_time = 0;  // s; duration of the ramps (half the duration when the profile is triangular)
  double peak_rate = 0;   // 1/s; = accel * accel_time
};

struct ArmTrajectory {
  std::vector<TrajectorySegment> segments;

  double duration() const { return segments.empty() ? 0.0 : segments.back().t0 + segments.back().duration; }
  // State at time t (clamped to [0, duration]); velocity and acceleration if asked.
  void sample(double t, ArmConfig& q, ArmConfig* qd = nullptr, ArmConfig* qdd = nullptr) const;
};

// Knots sampled at a fixed rate, the last exactly at the end: what an executor or simulator consumes.
struct SampledTrajectory {
  std::vector<double> times;             // s, from 0
  std::vector<ArmConfig> positions;      // rad
  std::vector<ArmConfig> velocities;     // rad/s
};

// Throws std::invalid_argument for an empty path or non-positive limits. Repeated waypoints are skipped.
ArmTrajectory time_parameterize(const std::vector<ArmConfig>& path, const JointLimits& limits);
SampledTrajectory sample_trajectory(const ArmTrajectory& trajectory, double rate_hz = 250.0);

}  // namespace htamp::motion
