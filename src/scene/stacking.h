// The stacking rule of the paper's spatial reasoning (§5): big or heavy objects may not be put on top of
// small or light ones; and nothing may be stacked in a region that forbids it (the transfer region).
#pragma once

#include "scene/problem.h"

namespace htamp::scene {

// May `top` rest directly on `bottom` by the feature rule? (Geometry — footprint, clearance — is separate.)
bool stacking_allowed(const MovableObject& top, const MovableObject& bottom);

}  // namespace htamp::scene
