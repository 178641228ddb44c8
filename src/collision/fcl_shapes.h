// Conversion of the geometry layer's primitives into FCL geometry. Internal to the collision layer:
// only .cpp files include it, so FCL's templates stay out of the headers other layers include.
#pragma once

#include <memory>

#include <fcl/geometry/collision_geometry.h>

#include "geometry/types.h"

namespace htamp::collision {

// The same primitive grown by delta on every face (negative delta shrinks it, never below 0.1 mm).
geometry::Shape inflated(const geometry::Shape& shape, double delta);

// A new FCL primitive of the shape's kind and size (its local frame is the shape's frame).
std::shared_ptr<fcl::CollisionGeometryd> make_fcl_geometry(const geometry::Shape& shape);

}  // namespace htamp::collision
