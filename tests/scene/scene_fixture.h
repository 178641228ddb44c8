// Shared set-up of the scene tests: the repository's robot model (loaded once), the problem files, and
// small helpers for poses and placements.
#pragma once

#include <cmath>
#include <string>

#include "geometry/ik.h"
#include "geometry/model_paths.h"
#include "geometry/robot_model.h"
#include "scene/grasp_check.h"
#include "scene/problem_yaml.h"

namespace htamp::scene::testing {

inline const geometry::RobotModel& yumi() {
  static const geometry::RobotModel model = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
  return model;
}

inline const geometry::IkSolver& ik(geometry::Arm arm) {
  static const geometry::IkSolver left(yumi(), geometry::Arm::Left), right(yumi(), geometry::Arm::Right);
  return arm == geometry::Arm::Left ? left : right;
}

inline std::string repo_path(const std::string& relative) { return std::string(HTAMP_SOURCE_DIR) + "/" + relative; }

inline const Problem& tray_shelf() {
  static const Problem p = load_problem_file(repo_path("domains/tray_shelf/tray_shelf.yaml"));
  return p;
}

// An upright pose standing on a surface at height `surface_z`.
inline Pose standing(const MovableObject& o, double x, double y, double surface_z, double yaw = 0.0) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, surface_z + 0.5 * o.height());
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

inline std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace htamp::scene::testing
