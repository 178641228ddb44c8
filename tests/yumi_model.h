// The YuMi model the tests plan and script with: loaded once per test binary from the project's URDF,
// with OMPL's console output silenced.
#pragma once

#include "geometry/model_paths.h"
#include "geometry/robot_model.h"
#include "motion/ompl_logging.h"

namespace htamp::testing {

inline const geometry::RobotModel& yumi() {
  motion::quiet_ompl_logging();
  static const geometry::RobotModel model = geometry::RobotModel::from_urdf_file(geometry::default_urdf_path());
  return model;
}

}  // namespace htamp::testing
