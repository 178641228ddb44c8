#include "motion/edge_checker.h"

#include <cmath>

namespace htamp::motion {

EdgeChecker::EdgeChecker(ArmStateChecker& states, const geometry::ArmKinematics& kinematics,
                         EdgeResolution resolution)
    : states_(&states), kin_(kinematics), resolution_(resolution) {}

const std::vector<double>& EdgeChecker::checkpoints(const ArmConfig& a, const ArmConfig& b) {
  ts_.clear();
  const ArmConfig d = b - a;
  const int n = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / resolution_.max_joint_step - 1e-9)));
  // Joint-space spacing first; then any interval whose TCP jumps too far is bisected (depth first, so the
  // parameters come out ascending).
  std::vector<Pending>& stack = pending_;
  stack.clear();
  Eigen::Vector3d prev = kin_.tcp(a).translation();
  for (int k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    const Eigen::Vector3d p = kin_.tcp(a + t * d).translation();
    stack.push_back({(k - 1.0) / n, t, prev, p});
    while (!stack.empty()) {
      Pending iv = stack.back();
      stack.pop_back();
      if ((iv.p1 - iv.p0).norm() <= resolution_.max_tcp_step ||
          static_cast<int>(ts_.size()) >= resolution_.max_states) {
        ts_.push_back(iv.t1);
        continue;
      }
      const double tm = 0.5 * (iv.t0 + iv.t1);
      const Eigen::Vector3d pm = kin_.tcp(a + tm * d).translation();
      stack.push_back({tm, iv.t1, pm, iv.p1});  // popped second
      stack.push_back({iv.t0, tm, iv.p0, pm});  // popped first
    }
    prev = p;
  }
  return ts_;
}

bool EdgeChecker::valid(const ArmConfig& a, const ArmConfig& b) {
  ++segments_;
  const std::vector<double>& ts = checkpoints(a, b);
  if (static_cast<int>(ts.size()) >= resolution_.max_states) return false;
  const ArmConfig d = b - a;
  const int n = static_cast<int>(ts.size());
  if (!states_->valid(b)) return false;
  // Coarse to fine over the intermediate states 0 .. n-2: midpoints of ever smaller index ranges.
  ranges_.clear();
  if (n > 1) ranges_.emplace_back(0, n - 2);
  for (size_t r = 0; r < ranges_.size(); ++r) {
    const auto [lo, hi] = ranges_[r];
    const int mid = (lo + hi) / 2;
    if (!states_->valid(a + ts[mid] * d)) return false;
    if (lo < mid) ranges_.emplace_back(lo, mid - 1);
    if (mid < hi) ranges_.emplace_back(mid + 1, hi);
  }
  return true;
}

bool EdgeChecker::valid(const ArmConfig& a, const ArmConfig& b, double& last_valid) {
  ++segments_;
  const std::vector<double>& ts = checkpoints(a, b);
  const ArmConfig d = b - a;
  last_valid = 0.0;
  if (static_cast<int>(ts.size()) >= resolution_.max_states) return false;
  for (double t : ts) {
    if (!states_->valid(a + t * d)) return false;
    last_valid = t;
  }
  return true;
}

}  // namespace htamp::motion
