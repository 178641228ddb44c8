// The other side of a MuJoCo contact, for code that asks what one geom touches.
#pragma once

#include <mujoco/mujoco.h>

namespace htamp::sim {

// The contact's other geom when it involves `geom`, else -1.
inline int contact_partner(const mjContact& c, int geom) {
  return c.geom1 == geom ? c.geom2 : c.geom2 == geom ? c.geom1 : -1;
}

}  // namespace htamp::sim
