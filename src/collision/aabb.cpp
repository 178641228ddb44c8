#include "collision/aabb.h"

#include <cmath>

namespace htamp::collision {

double Aabb::distance_lower_bound(const Aabb& o) const {
  const Eigen::Vector3d gap = (o.lo - hi).cwiseMax(lo - o.hi).cwiseMax(0.0);
  return gap.norm();
}

Aabb shape_aabb(const geometry::Shape& shape, const geometry::Pose& world_T_shape) {
  using Kind = geometry::Shape::Kind;
  const Eigen::Matrix3d& r = world_T_shape.linear();
  const Eigen::Vector3d c = world_T_shape.translation();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (shape.kind) {
    case Kind::Box:
      // Extent along world axis i of a rotated box: sum_j |R_ij| * half_j.
      half = r.cwiseAbs() * (0.5 * shape.dims);
      break;
    case Kind::Cylinder: {
      // A disc of radius rad with normal a spans rad * sqrt(1 - a_i^2) along axis i; add the axis half-length.
      const double rad = shape.dims.x(), h = 0.5 * shape.dims.y();
      const Eigen::Vector3d a = r.col(2);
      for (int i = 0; i < 3; ++i) half[i] = std::abs(a[i]) * h + rad * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
      break;
    }
    case Kind::Capsule: {
      const double rad = shape.dims.x(), h = 0.5 * shape.dims.y();
      half = r.col(2).cwiseAbs() * h + Eigen::Vector3d::Constant(rad);
      break;
    }
    case Kind::Sphere:
      half = Eigen::Vector3d::Constant(shape.dims.x());
      break;
  }
  return Aabb{c - half, c + half};
}

}  // namespace htamp::collision
