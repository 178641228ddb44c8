// Randomized shortcutting of a joint-space path, validated by the same EdgeChecker (and so the same
// resolution) as the planner. Deterministic given its seed.
//
// Each attempt picks two points at random arc-length positions on different segments and replaces the
// stretch between them by a straight segment if that is shorter and valid; the new corner points are checked
// together with the pieces of the old segments that lead to them, so every segment of the result has been
// validated at the stated resolution exactly as it is. A final pass drops waypoints whose neighbours see
// each other.
#pragma once

#include <cstdint>
#include <vector>

#include "motion/edge_checker.h"

namespace htamp::motion {

struct ShortcutOptions {
  int attempts = 60;
  int give_up_after = 15;  // consecutive attempts without an accepted shortcut end the random phase
  uint64_t seed = 0;
};

struct ShortcutStats {
  int attempts = 0;
  int accepted = 0;
};

double path_length(const std::vector<ArmConfig>& path);  // sum of joint-space Euclidean segment lengths

ShortcutStats shortcut_path(std::vector<ArmConfig>& path, EdgeChecker& edges, const ShortcutOptions& options);

}  // namespace htamp::motion
