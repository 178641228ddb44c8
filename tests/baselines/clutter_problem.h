// The generated clutter problem the baseline tests plan on.
#pragma once

#include "scene/clutter.h"

namespace htamp::baselines {

inline scene::Problem clutter(int n, uint64_t seed) {
  scene::ClutterParams p;
  p.objects = n;
  p.seed = seed;
  return scene::generate_clutter(p).problem;
}

}  // namespace htamp::baselines
