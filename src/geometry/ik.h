// Inverse kinematics for one 7-DOF arm to a 6-D TCP pose: damped least squares with joint limits and
// seeded random restarts. Deterministic: every random choice comes from IkRequest::seed.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "geometry/kinematics.h"

namespace htamp::geometry {

struct IkRequest {
  Pose target = Pose::Identity();       // world_T_tcp wanted
  std::optional<ArmConfig> preferred;   // tried first, and solutions are sorted by distance to it
  int max_solutions = 1;                // stop after this many distinct solutions
  int max_attempts = 64;                // random restarts (the preferred seed counts as one)
  double position_tolerance = 1e-4;     // m
  double orientation_tolerance = 1e-3;  // rad
  double distinct_threshold = 0.1;      // two solutions are distinct if max |dq_i| exceeds this (rad)
  uint64_t seed = 0;                    // for the random restarts
  // Optional acceptance test, e.g. "collision-free": solutions it rejects are not returned.
  std::function<bool(const ArmConfig&)> accept;
  int max_iterations = 100;             // damped least-squares iterations per restart
};

struct IkResult {
  std::vector<ArmConfig> solutions;     // each within limits and within tolerance of the target
  int attempts = 0;                     // restarts used
  bool ok() const { return !solutions.empty(); }
};

class IkSolver {
 public:
  IkSolver(const RobotModel& model, Arm arm);
  IkResult solve(const IkRequest& request) const;
  const ArmKinematics& kinematics() const { return kin_; }

  // Pose error of q against target: position (m) and rotation angle (rad).
  struct PoseError {
    double position = 0, orientation = 0;
  };
  PoseError error(const ArmConfig& q, const Pose& target) const;

 private:
  // One Levenberg-Marquardt descent from q (changed in place, kept within limits); true if it reached
  // the tolerances.
  bool descend(ArmConfig& q, const IkRequest& request) const;
  // Maps q into the limits: revolute joints by whole turns where that fits, then by clamping.
  void into_limits(ArmConfig& q) const;

  ArmKinematics kin_;
};

}  // namespace htamp::geometry
