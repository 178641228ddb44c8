// The YuMi model the sim tests script with: loaded once per test binary from the project's URDF.
#pragma once

#include "geometry/robot_model.h"

namespace htamp::sim::testing {

inline const geometry::RobotModel& robot_model() {
  static const geometry::RobotModel model =
      geometry::RobotModel::from_urdf_file(geometry::RobotModel::default_urdf_path());
  return model;
}

}  // namespace htamp::sim::testing
