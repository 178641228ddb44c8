#include "reasoning/spatial.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"

namespace htamp::reasoning {
namespace {

double bounding_radius(const scene::UprightSolid& s) { return s.disc ? s.radius : s.half.norm(); }

}  // namespace

PlacementResult sample_placement(const scene::MovableObject& object, const scene::Pose& current,
                                 const PlacementRequest& r) {
  PlacementResult out;
  double best = -1e9;
  Random rng(r.seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull);
  scene::Pose rect = scene::Pose::Identity();
  rect.translation() = Eigen::Vector3d(r.center.x(), r.center.y(), r.surface_z);
  for (int i = 0; i < r.samples; ++i) {
    scene::Pose p = current;
    const Eigen::Vector2d half = 0.5 * r.sample_size.value_or(r.size);
    p.translation() = Eigen::Vector3d(rng.uniform(r.center.x() - half.x(), r.center.x() + half.x()),
                                      rng.uniform(r.center.y() - half.y(), r.center.y() + half.y()),
                                      r.surface_z + 0.5 * object.height());
    if (r.yaw_pivot) {
      const Eigen::Vector2d from = current.translation().head<2>() - *r.yaw_pivot;
      const Eigen::Vector2d to = p.translation().head<2>() - *r.yaw_pivot;
      double turn = std::atan2(to.y(), to.x()) - std::atan2(from.y(), from.x());
      if (r.turn_step > 0) turn = r.turn_step * std::round(turn / r.turn_step);
      p.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix() * current.linear();
    }
    const scene::UprightSolid s = scene::solid_at(object, p);
    if (!scene::footprint_inside(s, rect, r.size, 0.0)) continue;
    bool kept_out = false;
    for (const auto& [c, radius] : r.keep_out)
      if ((p.translation().head<2>() - c).norm() < radius) kept_out = true;
    if (kept_out) continue;
    bool clear = true;
    for (const Occupant& o : r.occupied)
      if (scene::footprints_overlap(s, o.solid, -r.gap)) {
        out.colliders.insert(o.name);
        clear = false;
      }
    if (!clear) continue;
    if (r.hand_from) {
      const Eigen::Vector2d c = p.translation().head<2>();
      const Eigen::Vector2d dir = (*r.hand_from - c).normalized();
      scene::UprightSolid hand;
      hand.disc = true;
      hand.radius = r.hand_radius;
      for (double d : r.hand_stations) {
        hand.center = c + d * dir;
        for (const Occupant& o : r.occupied)
          if (scene::footprints_overlap(hand, o.solid, 0.0)) {
            out.colliders.insert(o.name);
            clear = false;
          }
      }
      if (!clear) continue;
    }
    if (!r.most_clearance) {
      out.ok = true;
      out.pose = p;
      out.colliders.clear();
      return out;
    }
    double clearance = 1e9;
    for (const Occupant& o : r.occupied)
      clearance = std::min(clearance, (o.solid.center - s.center).norm() - bounding_radius(o.solid) - bounding_radius(s));
    if (clearance > best) {
      best = clearance;
      out.ok = true;
      out.pose = p;
      if (best >= r.enough_clearance) break;
    }
  }
  if (out.ok) out.colliders.clear();
  return out;
}

}  // namespace htamp::reasoning
