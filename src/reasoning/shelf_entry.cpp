#include "reasoning/shelf_entry.h"

#include <cmath>

#include "scene/overlap.h"

namespace htamp::reasoning {

bool under_ceiling(const scene::Problem& p, const scene::MovableObject& object, const scene::Pose& at) {
  const double bottom = at.translation().z() - 0.5 * object.height();
  for (const scene::Region& r : p.regions) {
    if (!std::isfinite(r.clearance)) continue;
    if (std::abs(bottom - r.pose.translation().z()) > 0.01) continue;
    if (scene::point_inside(at.translation().head<2>(), r.pose, r.size, 1e-9)) return true;
  }
  return false;
}

}  // namespace htamp::reasoning
