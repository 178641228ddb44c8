// Axis-aligned bounding boxes of placed primitives: the broad-phase filter in front of every FCL call.
//
// FCL's CollisionObject::computeAABB bounds a rotated shape by its bounding sphere, which for the long thin
// links of an arm is several times too large; the boxes here are exact for the rotated primitive, so far fewer
// pairs reach the narrow phase.
#pragma once

#include <Eigen/Core>

#include "geometry/types.h"

namespace htamp::collision {

struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);   // empty box: lo > hi
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);

  bool empty() const { return lo.x() > hi.x(); }
  bool overlaps(const Aabb& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y() &&
           lo.z() <= o.hi.z() && o.lo.z() <= hi.z();
  }
  void merge(const Aabb& o) {
    lo = lo.cwiseMin(o.lo);
    hi = hi.cwiseMax(o.hi);
  }
  // Lower bound on the distance between anything inside this box and anything inside o (0 if they overlap).
  double distance_lower_bound(const Aabb& o) const;
};

// Tight box around a primitive placed at world_T_shape (z is the axis of cylinders and capsules).
Aabb shape_aabb(const geometry::Shape& shape, const geometry::Pose& world_T_shape);

}  // namespace htamp::collision
