#include "scene/stacking.h"

namespace htamp::scene {

bool stacking_allowed(const MovableObject& top, const MovableObject& bottom) {
  const bool top_is_big_or_heavy = top.features.big || top.features.heavy;
  const bool bottom_is_small_or_light = bottom.features.small || bottom.features.light;
  return !(top_is_big_or_heavy && bottom_is_small_or_light);
}

}  // namespace htamp::scene
