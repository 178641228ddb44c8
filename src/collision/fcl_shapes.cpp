#include "collision/fcl_shapes.h"

#include <algorithm>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

namespace htamp::collision {

namespace {
constexpr double kMinSize = 1e-4;  // m; FCL misbehaves on degenerate primitives
}

geometry::Shape inflated(const geometry::Shape& shape, double delta) {
  using Kind = geometry::Shape::Kind;
  geometry::Shape out = shape;
  switch (shape.kind) {
    case Kind::Box:
      out.dims = (shape.dims.array() + 2 * delta).max(kMinSize).matrix();
      break;
    case Kind::Cylinder:
      out.dims.x() = std::max(kMinSize, shape.dims.x() + delta);
      out.dims.y() = std::max(kMinSize, shape.dims.y() + 2 * delta);
      break;
    case Kind::Capsule:  // the rounded caps grow with the radius; the straight part keeps its length
    case Kind::Sphere:
      out.dims.x() = std::max(kMinSize, shape.dims.x() + delta);
      break;
  }
  return out;
}

std::shared_ptr<fcl::CollisionGeometryd> make_fcl_geometry(const geometry::Shape& shape) {
  using Kind = geometry::Shape::Kind;
  std::shared_ptr<fcl::CollisionGeometryd> g;
  switch (shape.kind) {
    case Kind::Box:
      g = std::make_shared<fcl::Boxd>(shape.dims.x(), shape.dims.y(), shape.dims.z());
      break;
    case Kind::Cylinder:
      g = std::make_shared<fcl::Cylinderd>(shape.dims.x(), shape.dims.y());
      break;
    case Kind::Capsule:
      g = std::make_shared<fcl::Capsuled>(shape.dims.x(), shape.dims.y());
      break;
    case Kind::Sphere:
      g = std::make_shared<fcl::Sphered>(shape.dims.x());
      break;
  }
  g->computeLocalAABB();
  return g;
}

}  // namespace htamp::collision
