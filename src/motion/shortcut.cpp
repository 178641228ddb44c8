#include "motion/shortcut.h"

#include <algorithm>

#include "core/random.h"

namespace htamp::motion {

namespace {
constexpr double kSame = 1e-6;  // rad; closer points are the same waypoint

// The point at arc length u along the path, and the index of the segment it lies on.
ArmConfig point_at(const std::vector<ArmConfig>& path, const std::vector<double>& cumulative, double u, int& seg) {
  seg = static_cast<int>(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin()) - 1;
  seg = std::clamp(seg, 0, static_cast<int>(path.size()) - 2);
  const double len = cumulative[seg + 1] - cumulative[seg];
  const double t = len > 0 ? std::clamp((u - cumulative[seg]) / len, 0.0, 1.0) : 0.0;
  return path[seg] + t * (path[seg + 1] - path[seg]);
}
}  // namespace

double path_length(const std::vector<ArmConfig>& path) {
  double len = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) len += (path[i + 1] - path[i]).norm();
  return len;
}

ShortcutStats shortcut_path(std::vector<ArmConfig>& path, EdgeChecker& edges, const ShortcutOptions& options) {
  ShortcutStats stats;
  if (path.size() < 3) return stats;
  // The straight line is the best possible shortcut: try it first.
  if (edges.valid(path.front(), path.back())) {
    path = {path.front(), path.back()};
    stats.accepted = 1;
    return stats;
  }
  Random rng(options.seed);
  std::vector<double> cumulative;
  int failures_in_row = 0;
  for (int attempt = 0; attempt < options.attempts && path.size() > 2 && failures_in_row < options.give_up_after;
       ++attempt) {
    ++stats.attempts;
    ++failures_in_row;  // reset below when the attempt succeeds
    cumulative.assign(1, 0.0);
    for (size_t i = 0; i + 1 < path.size(); ++i) cumulative.push_back(cumulative.back() + (path[i + 1] - path[i]).norm());
    double u1 = rng.uniform_canonical(0.0, cumulative.back()), u2 = rng.uniform_canonical(0.0, cumulative.back());
    if (u1 > u2) std::swap(u1, u2);
    int s1 = 0, s2 = 0;
    ArmConfig a = point_at(path, cumulative, u1, s1);
    ArmConfig b = point_at(path, cumulative, u2, s2);
    if (s1 == s2) continue;                             // one straight segment: nothing to gain
    if ((b - a).norm() >= u2 - u1 - kSame) continue;    // no shorter
    const bool a_is_vertex = (a - path[s1]).norm() < kSame;
    const bool b_is_vertex = (b - path[s2 + 1]).norm() < kSame;
    if (a_is_vertex) a = path[s1];
    if (b_is_vertex) b = path[s2 + 1];
    // The new segment first (most likely to fail), then the pieces of the old segments up to a and from b
    // (which also check a and b themselves).
    if (!edges.valid(a, b)) continue;
    if (!a_is_vertex && !edges.valid(path[s1], a)) continue;
    if (!b_is_vertex && !edges.valid(b, path[s2 + 1])) continue;
    std::vector<ArmConfig> next(path.begin(), path.begin() + s1 + 1);
    if (!a_is_vertex) next.push_back(a);
    if (!b_is_vertex) next.push_back(b);
    next.insert(next.end(), path.begin() + s2 + 1, path.end());
    path = std::move(next);
    ++stats.accepted;
    failures_in_row = 0;
  }
  for (size_t i = 1; i + 1 < path.size();) {
    if (edges.valid(path[i - 1], path[i + 1])) {
      path.erase(path.begin() + static_cast<long>(i));
      ++stats.accepted;
    } else {
      ++i;
    }
  }
  return stats;
}

}  // namespace htamp::motion#include "core/random.h"

