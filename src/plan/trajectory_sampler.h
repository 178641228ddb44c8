// Setpoints along a trajectory step at any time: what the executor feeds the position actuators.
#pragma once

#include <vector>

#include "plan/plan.h"

namespace htamp::plan {

struct Setpoint {
  std::vector<double> position;
  std::vector<double> velocity;  // the reference velocity, used as a damping feed-forward
};

// Piecewise-linear between samples when the step has no velocities, cubic Hermite when it has them. Times
// before 0 or after the end clamp to the first or last sample (with zero velocity).
void sample_trajectory(const PlanStep& step, double t, Setpoint& out);

}  // namespace htamp::plan
