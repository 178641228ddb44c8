// Discrete validation of a straight joint-space segment at a stated resolution.
//
// The checked states are spaced so that between consecutive ones no joint moves more than max_joint_step
// and the TCP moves less than max_tcp_step (the TCP bound is enforced on the states' actual TCP positions:
// intervals whose TCP jump is too large are bisected until it is not). Everything that validates motion —
// RRT-Connect's extensions and the shortcutting — goes through this one checker.
#pragma once

#include <vector>

#include "geometry/kinematics.h"
#include "motion/arm_state_checker.h"

namespace htamp::motion {

struct EdgeResolution {
  double max_joint_step = 0.02;  // rad, per joint between checked states
  double max_tcp_step = 0.01;    // m, TCP displacement between checked states
  int max_states = 20000;        // per segment; a longer one is rejected as invalid
};

class EdgeChecker {
 public:
  EdgeChecker(ArmStateChecker& states, const geometry::ArmKinematics& kinematics, EdgeResolution resolution = {});

  // a is assumed valid (as OMPL assumes); b and the states between are checked, b first, then coarse to fine
  // so that a blocked segment is usually rejected after few checks.
  bool valid(const ArmConfig& a, const ArmConfig& b);
  // Checks in order from a; on failure, last_valid is the fraction of the way (0..1) of the last valid state.
  bool valid(const ArmConfig& a, const ArmConfig& b, double& last_valid);

  // The interpolation parameters in (0, 1] of the states that would be checked, ascending (1 last).
  const std::vector<double>& checkpoints(const ArmConfig& a, const ArmConfig& b);

  const EdgeResolution& resolution() const { return resolution_; }
  long segments() const { return segments_; }

 private:
  ArmStateChecker* states_;
  geometry::ArmKinematics kin_;
  EdgeResolution resolution_;
  long segments_ = 0;
  // Scratch, reused across calls.
  struct Pending {
    double t0, t1;
    Eigen::Vector3d p0, p1;
  };
  std::vector<Pending> pending_;
  std::vector<double> ts_;
  std::vector<std::pair<int, int>> ranges_;
};

}  // namespace htamp::motion
