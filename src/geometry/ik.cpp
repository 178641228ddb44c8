#include "geometry/ik.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"

namespace htamp::geometry {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Jacobian = Eigen::Matrix<double, 6, kArmDof>;

// 6-D error (position; rotation vector), both in the world frame, that takes `current` onto `target`.
Vector6 pose_error(const Pose& current, const Pose& target) {
  Vector6 e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

double max_abs_diff(const ArmConfig& a, const ArmConfig& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace

IkSolver::IkSolver(const RobotModel& model, Arm arm) : kin_(model, arm) {}

IkSolver::PoseError IkSolver::error(const ArmConfig& q, const Pose& target) const {
  const Vector6 e = pose_error(kin_.tcp(q), target);
  return {e.head<3>().norm(), e.tail<3>().norm()};
}

void IkSolver::into_limits(ArmConfig& q) const {
  const ArmChain& c = kin_.chain();
  for (int k = 0; k < kArmDof; ++k) {
    // Joints 4 and 6 (ABB) span more than a turn: q and q +- 2 pi are the same pose, so wrap before clamping.
    if (q[k] > c.upper[k] && q[k] - 2 * M_PI >= c.lower[k]) q[k] -= 2 * M_PI;
    if (q[k] < c.lower[k] && q[k] + 2 * M_PI <= c.upper[k]) q[k] += 2 * M_PI;
    q[k] = std::clamp(q[k], c.lower[k], c.upper[k]);
  }
}

bool IkSolver::descend(ArmConfig& q, const IkRequest& r) const {
  // Descend a little past the tolerances: the last quadratic step is almost free and leaves margin.
  const double ptol = 0.1 * r.position_tolerance, otol = 0.1 * r.orientation_tolerance;
  constexpr double kMaxStep = 0.5;  // rad per iteration: keeps the linearization honest far from the goal
  Jacobian jac;
  Vector6 e = pose_error(kin_.tcp_and_jacobian(q, jac), r.target);
  double cost = e.squaredNorm();
  double lambda = 1e-2;  // Levenberg-Marquardt damping (squared): grows on rejected steps, shrinks on accepted
  int stalled = 0;
  constexpr int kProgressWindow = 10;
  constexpr double kProgressFactor = 0.1;
  double window_start = cost;
  for (int it = 0; it < r.max_iterations; ++it) {
    if (e.head<3>().norm() < ptol && e.tail<3>().norm() < otol) return true;
    const Eigen::Matrix<double, 6, 6> a = jac * jac.transpose() + lambda * Eigen::Matrix<double, 6, 6>::Identity();
    ArmConfig dq = jac.transpose() * a.ldlt().solve(e);
    const double biggest = dq.cwiseAbs().maxCoeff();
    if (biggest > kMaxStep) dq *= kMaxStep / biggest;
    ArmConfig trial = q + dq;
    into_limits(trial);
    Jacobian trial_jac;
    const Vector6 trial_e = pose_error(kin_.tcp_and_jacobian(trial, trial_jac), r.target);
    const double trial_cost = trial_e.squaredNorm();
    if (trial_cost < cost) {
      stalled = cost - trial_cost < 1e-9 * cost ? stalled + 1 : 0;
      q = trial;
      e = trial_e;
      jac = trial_jac;
      cost = trial_cost;
      lambda = std::max(lambda * 0.3, 1e-8);
    } else {
      lambda *= 10;
      ++stalled;
    }
    // Stuck in a local minimum (usually against a joint limit): a fresh restart is cheaper.
    if (stalled > 8 || lambda > 1e4) return false;
    // Near a solution the squared error falls by orders of magnitude in a few steps; a descent that has
    // not cut it tenfold in ten is crawling along a limit or into a local minimum. Without this test such
    // descents took two thirds of all IK iterations in clutter reasoning and rarely arrived.
    if (it % kProgressWindow == kProgressWindow - 1) {
      if (cost > kProgressFactor * window_start) return false;
      window_start = cost;
    }
  }
  return e.head<3>().norm() < ptol && e.tail<3>().norm() < otol;
}

IkResult IkSolver::solve(const IkRequest& r) const {
  IkResult result;
  const ArmChain& c = kin_.chain();
  Random rng(r.seed);  // core/random.h: the same restarts on every standard library
  const int wanted = std::max(1, r.max_solutions);
  for (int attempt = 0; attempt < r.max_attempts && static_cast<int>(result.solutions.size()) < wanted; ++attempt) {
    ArmConfig q;
    if (attempt == 0 && r.preferred) {
      q = *r.preferred;
      into_limits(q);
    } else {
      for (int k = 0; k < kArmDof; ++k) q[k] = rng.uniform(c.lower[k], c.upper[k]);
    }
    result.attempts = attempt + 1;
    if (!descend(q, r)) continue;
    // Belt and braces: only configurations that verifiably reach the pose within limits are returned.
    const PoseError err = error(q, r.target);
    if (err.position > r.position_tolerance || err.orientation > r.orientation_tolerance) continue;
    if (!kin_.within_limits(q)) continue;
    const bool distinct = std::all_of(result.solutions.begin(), result.solutions.end(), [&](const ArmConfig& s) {
      return max_abs_diff(s, q) > r.distinct_threshold;
    });
    if (!distinct) continue;
    if (r.accept && !r.accept(q)) continue;
    result.solutions.push_back(q);
  }
  if (r.preferred) {
    const ArmConfig p = *r.preferred;
    std::stable_sort(result.solutions.begin(), result.solutions.end(),
                     [&](const ArmConfig& a, const ArmConfig& b) { return (a - p).norm() < (b - p).norm(); });
  }
  return result;
}

}  // namespace htamp::geometry
