#include "motion/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace htamp::motion {

JointLimits joint_limits(const geometry::ArmChain& chain, double velocity_scale, double ramp_time) {
  JointLimits limits;
  limits.max_velocity = chain.max_velocity * velocity_scale;
  limits.max_acceleration = limits.max_velocity / ramp_time;
  return limits;
}

ArmTrajectory time_parameterize(const std::vector<ArmConfig>& path, const JointLimits& limits) {
  if (path.empty()) throw std::invalid_argument("time_parameterize: empty path");
  if ((limits.max_velocity.array() <= 0).any() || (limits.max_acceleration.array() <= 0).any())
    throw std::invalid_argument("time_parameterize: limits must be positive");
  ArmTrajectory out;
  double t = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const ArmConfig dq = path[i + 1] - path[i];
    if (dq.cwiseAbs().maxCoeff() < 1e-12) continue;
    // The shared profile s(t) must respect every joint: |dq_i| * s' <= v_i and |dq_i| * s'' <= a_i.
    double rate = std::numeric_limits<double>::infinity(), accel = rate;
    for (int k = 0; k < geometry::kArmDof; ++k) {
      const double d = std::abs(dq[k]);
      if (d < 1e-12) continue;
      rate = std::min(rate, limits.max_velocity[k] / d);
      accel = std::min(accel, limits.max_acceleration[k] / d);
    }
    TrajectorySegment seg;
    seg.t0 = t;
    seg.q0 = path[i];
    seg.dq = dq;
    seg.accel = accel;
    if (rate * rate / accel >= 1.0) {  // triangular: the peak rate is never reached over a unit distance
      seg.accel_time = std::sqrt(1.0 / accel);
      seg.peak_rate = accel * seg.accel_time;
      seg.duration = 2 * seg.accel_time;
    } else {
      seg.accel_time = rate / accel;
      seg.peak_rate = rate;
      seg.duration = 2 * seg.accel_time + (1.0 - rate * rate / accel) / rate;
    }
    t += seg.duration;
    out.segments.push_back(seg);
  }
  if (out.segments.empty()) {  // a path that does not move: one zero-length segment keeps sample() defined
    TrajectorySegment seg;
    seg.q0 = path.front();
    out.segments.push_back(seg);
  }
  return out;
}

void ArmTrajectory::sample(double t, ArmConfig& q, ArmConfig* qd, ArmConfig* qdd) const {
  if (segments.empty()) throw std::invalid_argument("ArmTrajectory::sample: empty trajectory");
  t = std::clamp(t, 0.0, duration());
  auto it = std::upper_bound(segments.begin(), segments.end(), t,
                             [](double time, const TrajectorySegment& s) { return time < s.t0; });
  const TrajectorySegment& seg = *std::prev(it == segments.begin() ? std::next(it) : it);
  const double u = std::clamp(t - seg.t0, 0.0, seg.duration);
  const double ta = seg.accel_time, tt = seg.duration;
  double s, ds, dds;
  if (tt <= 0) {
    s = 1, ds = 0, dds = 0;
  } else if (u < ta) {
    s = 0.5 * seg.accel * u * u, ds = seg.accel * u, dds = seg.accel;
  } else if (u <= tt - ta) {
    s = 0.5 * seg.accel * ta * ta + seg.peak_rate * (u - ta), ds = seg.peak_rate, dds = 0;
  } else {
    const double r = tt - u;
    s = 1.0 - 0.5 * seg.accel * r * r, ds = seg.accel * r, dds = -seg.accel;
  }
  q = seg.q0 + seg.dq * s;
  if (qd) *qd = seg.dq * ds;
  if (qdd) *qdd = seg.dq * dds;
}

SampledTrajectory sample_trajectory(const ArmTrajectory& trajectory, double rate_hz) {
  if (rate_hz <= 0) throw std::invalid_argument("sample_trajectory: rate must be positive");
  SampledTrajectory out;
  const double total = trajectory.duration();
  const int n = static_cast<int>(std::ceil(total * rate_hz - 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(total, i / rate_hz);
    ArmConfig q, qd;
    trajectory.sample(t, q, &qd);
    out.times.push_back(t);
    out.positions.push_back(q);
    out.velocities.push_back(qd);
  }
  return out;
}

}  // namespace htamp::motion
