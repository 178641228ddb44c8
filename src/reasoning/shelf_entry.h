// Placements under a ceiling (a shelf level: a region with a finite clearance): the object cannot be
// lowered from above there, so a side grasp slides it in horizontally along the grasp's approach.
#pragma once

#include "scene/problem.h"

namespace htamp::reasoning {

// Does the object standing at `world_T_object` stand in a region with a finite clearance (on its surface)?
bool under_ceiling(const scene::Problem& problem, const scene::MovableObject& object, const scene::Pose& world_T_object);

}  // namespace htamp::reasoning
