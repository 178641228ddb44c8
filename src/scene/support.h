// What rests on what: support surfaces, the resting relation and region membership, computed from the
// geometry (so files need not state it and cannot state it wrongly).
#pragma once

#include <string>
#include <vector>

#include "scene/problem.h"

namespace htamp::scene {

// Heights closer than this count as touching (resting contact).
constexpr double kRestTolerance = 1e-5;  // m

// Height of the top surface of `support` ("table", a region, a fixed or a movable object) under the world
// point (x, y), or NaN when it has no surface there.
double support_top_at(const Problem& problem, const std::string& support, double x, double y);

// The thing `object` rests on: "table", a fixed object's name or a movable object's name, or "" when its
// bottom touches no surface under its centre (it floats, or is sunk into something).
std::string find_support(const Problem& problem, const MovableObject& object);

// True when `object` rests directly on the region's surface with its whole footprint inside the region.
bool rests_on_region(const MovableObject& object, const Region& region);

// Movable objects resting directly on the region's surface, in problem order.
std::vector<const MovableObject*> objects_on_region(const Problem& problem, const Region& region);

}  // namespace htamp::scene
