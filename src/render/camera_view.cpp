#include "render/camera_view.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace htamp::render {

const char* camera_view_name(CameraView view) {
  switch (view) {
    case CameraView::Front: return "front";
    case CameraView::Top: return "top";
    case CameraView::Left: return "left";
    case CameraView::Right: return "right";
  }
  return "?";
}

CameraView parse_camera_view(std::string_view name) {
  if (name == "front") return CameraView::Front;
  if (name == "top") return CameraView::Top;
  if (name == "left") return CameraView::Left;
  if (name == "right") return CameraView::Right;
  throw InputError("unknown camera '" + std::string(name) + "' (front, top, left or right)");
}

mjvCamera make_camera(CameraView view, const CameraTarget& target) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = target.lookat[i];
  const double e = target.half_extent;
  // MuJoCo's free camera looks along (cos el cos az, cos el sin az, sin el): azimuth 180 looks towards -x,
  // i.e. from in front of the table back at the robot, which stands at the world origin facing +x.
  switch (view) {
    case CameraView::Front:
      cam.azimuth = 180;
      cam.elevation = -28;
      cam.distance = 2.5 * e;
      cam.lookat[0] -= 0.1;   // towards the robot: the front of the table is empty space
      cam.lookat[2] += 0.18;  // aim above the table so the robot's shoulders stay in view
      break;
    case CameraView::Top:
      cam.azimuth = 180;
      cam.elevation = -89.9;
      cam.distance = 2.6 * e;
      break;
    case CameraView::Left:
    case CameraView::Right: {
      // From behind and above the shoulder, looking at the centre of that arm's half of the table.
      const double side = view == CameraView::Left ? 1.0 : -1.0;
      cam.lookat[1] += side * 0.4 * e;
      cam.azimuth = side * -25.0;
      cam.elevation = -45;
      cam.distance = 1.8 * e;
      break;
    }
  }
  return cam;
}

}  // namespace htamp::render
