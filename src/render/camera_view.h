// The named viewpoints of rendered frames: front (facing the robot across the table), top (straight down),
// left and right (over each arm's shoulder, looking at that arm's half of the table).
#pragma once

#include <mujoco/mujoco.h>

#include <string_view>

namespace htamp::render {

enum class CameraView { Front, Top, Left, Right };

const char* camera_view_name(CameraView view);
// "front", "top", "left", "right"; throws htamp::InputError otherwise.
CameraView parse_camera_view(std::string_view name);

// What the camera looks at: a point (the table's centre on its top surface) and the half-size of the area
// to keep in view.
struct CameraTarget {
  double lookat[3] = {0.45, 0.0, 0.0};
  double half_extent = 0.6;
};

mjvCamera make_camera(CameraView view, const CameraTarget& target);

}  // namespace htamp::render
