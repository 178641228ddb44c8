#include "plan/path_timing.h"

#include <algorithm>
#include <cmath>

namespace htamp::plan {
namespace {

double smoothstep(double tau) { return tau * tau * (3 - 2 * tau); }

// tau in [0, 1] with smoothstep(tau) = u (smoothstep is increasing on [0, 1]).
double inverse_smoothstep(double u) {
  double lo = 0, hi = 1;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (smoothstep(mid) < u ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double max_abs_step(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

}  // namespace

PlanStep timed_trajectory(PlanArm arm, const std::vector<std::vector<double>>& waypoints,
                          const PathTimingLimits& limits) {
  PlanStep s;
  s.kind = StepKind::Trajectory;
  s.arm = arm;
  // Densify (no joint moves more than max_sample_step between rows) so that interpolating linearly between
  // rows follows the smooth profile instead of jumping to full speed along a long segment.
  std::vector<std::vector<double>> rows;
  for (const auto& w : waypoints) {
    if (rows.empty()) {
      rows.push_back(w);
      continue;
    }
    const std::vector<double> from = rows.back();
    const double step = max_abs_step(from, w);
    if (step <= 1e-9) continue;
    const int pieces = std::max(1, static_cast<int>(std::ceil(step / limits.max_sample_step)));
    for (int k = 1; k <= pieces; ++k) {
      std::vector<double> q(w.size());
      for (std::size_t j = 0; j < w.size(); ++j) q[j] = from[j] + (w[j] - from[j]) * k / pieces;
      rows.push_back(q);
    }
  }
  if (rows.empty()) return s;
  // Progress is measured by the largest joint displacement along the path (the joint that limits speed).
  std::vector<double> progress(rows.size(), 0.0);
  for (std::size_t i = 1; i < rows.size(); ++i) progress[i] = progress[i - 1] + max_abs_step(rows[i - 1], rows[i]);
  const double total = progress.back();
  // Smoothstep's peak rate is 1.5: the duration that keeps the fastest joint at the limit.
  const double duration = std::max(limits.min_duration, 1.5 * total / limits.max_joint_speed);
  if (rows.size() == 1) {
    s.times = {0.0, duration};
    s.positions = {rows[0], rows[0]};
    return s;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    s.times.push_back(i == 0 ? 0.0 : i + 1 == rows.size() ? duration : duration * inverse_smoothstep(progress[i] / total));
    s.positions.push_back(rows[i]);
  }
  // Bisection rounding could tie two neighbouring times; keep them strictly increasing.
  for (std::size_t i = 1; i < s.times.size(); ++i) s.times[i] = std::max(s.times[i], s.times[i - 1] + 1e-6);
  return s;
}

PlanStep timed_path(geometry::Arm arm, const std::vector<geometry::ArmConfig>& path, const PathTimingLimits& limits) {
  std::vector<std::vector<double>> rows;
  for (const geometry::ArmConfig& q : path) rows.emplace_back(q.data(), q.data() + q.size());
  return timed_trajectory(plan_arm(arm), rows, limits);
}

}  // namespace htamp::plan
