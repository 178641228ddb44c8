#include "plan/trajectory_sampler.h"

#include <algorithm>

namespace htamp::plan {

void sample_trajectory(const PlanStep& step, double t, Setpoint& out) {
  const std::size_t width = step.positions.front().size();
  out.position.assign(width, 0.0);
  out.velocity.assign(width, 0.0);
  const std::vector<double>& times = step.times;
  if (times.size() == 1 || t <= times.front()) {
    out.position = step.positions.front();
    return;
  }
  if (t >= times.back()) {
    out.position = step.positions.back();
    return;
  }
  // Segment i spans [times[i], times[i+1]).
  std::size_t i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double h = times[i + 1] - times[i];
  const double s = (t - times[i]) / h;
  const std::vector<double>& p0 = step.positions[i];
  const std::vector<double>& p1 = step.positions[i + 1];
  if (step.velocities.empty()) {
    for (std::size_t k = 0; k < width; ++k) {
      out.position[k] = p0[k] + s * (p1[k] - p0[k]);
      out.velocity[k] = (p1[k] - p0[k]) / h;
    }
    return;
  }
  const std::vector<double>& v0 = step.velocities[i];
  const std::vector<double>& v1 = step.velocities[i + 1];
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  for (std::size_t k = 0; k < width; ++k) {
    out.position[k] = h00 * p0[k] + h10 * h * v0[k] + h01 * p1[k] + h11 * h * v1[k];
    out.velocity[k] = (d00 * p0[k] + d01 * p1[k]) / h + d10 * v0[k] + d11 * v1[k];
  }
}

}  // namespace htamp::plan
