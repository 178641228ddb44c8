#include "scene/support.h"

#include <cmath>

#include "scene/overlap.h"

namespace htamp::scene {

double support_top_at(const Problem& p, const std::string& support, double x, double y) {
  if (support == "table") {
    Pose table = Pose::Identity();
    table.translation() = Eigen::Vector3d(p.table.center.x(), p.table.center.y(), p.table.top_z);
    return point_inside({x, y}, table, p.table.size, 0.0) ? p.table.top_z : std::nan("");
  }
  if (const Region* region = p.find_region(support))
    return point_inside({x, y}, region->pose, region->size, 0.0) ? region->pose.translation().z() : std::nan("");
  if (const FixedObject* f = p.find_fixed(support)) {
    // The highest part top under the point: a tray's floor between its walls, a box's top.
    double best = std::nan("");
    for (const BoxPart& part : f->parts) {
      const Pose w = f->pose * part.pose;
      if (!point_inside({x, y}, w, part.size.head<2>(), 0.0)) continue;
      const double top = w.translation().z() + 0.5 * part.size.z();
      if (std::isnan(best) || top > best) best = top;
    }
    return best;
  }
  if (const MovableObject* m = p.find_movable(support)) {
    const UprightSolid s = solid_of(*m);
    const bool under = s.disc ? (Eigen::Vector2d(x, y) - s.center).norm() <= s.radius
                              : point_inside({x, y}, m->pose, m->size.head<2>(), 0.0);
    return under ? s.z_max : std::nan("");
  }
  return std::nan("");
}

std::string find_support(const Problem& p, const MovableObject& o) {
  const Eigen::Vector3d c = o.pose.translation();
  const double bottom = c.z() - 0.5 * o.height();
  auto touches = [&](const std::string& name) {
    const double top = support_top_at(p, name, c.x(), c.y());
    return !std::isnan(top) && std::abs(top - bottom) <= kRestTolerance;
  };
  // A fixed object's inner surface (a shelf level) can sit at any height, so check every part's top rather
  // than the highest under the centre.
  for (const FixedObject& f : p.fixed) {
    for (const BoxPart& part : f.parts) {
      const Pose w = f.pose * part.pose;
      if (point_inside(c.head<2>(), w, part.size.head<2>(), 0.0) &&
          std::abs(w.translation().z() + 0.5 * part.size.z() - bottom) <= kRestTolerance)
        return f.name;
    }
  }
  for (const MovableObject& m : p.movable)
    if (&m != &o && m.name != o.name && touches(m.name)) return m.name;
  if (touches("table")) return "table";
  return "";
}

bool rests_on_region(const MovableObject& o, const Region& g) {
  const double bottom = o.pose.translation().z() - 0.5 * o.height();
  if (std::abs(bottom - g.pose.translation().z()) > kRestTolerance) return false;
  return footprint_inside(solid_of(o), g.pose, g.size, kRestTolerance);
}

std::vector<const MovableObject*> objects_on_region(const Problem& p, const Region& g) {
  std::vector<const MovableObject*> out;
  for (const MovableObject& o : p.movable)
    if (o.support == g.support && rests_on_region(o, g)) out.push_back(&o);
  return out;
}

}  // namespace htamp::scene
