// The cache of geometric details: answers of single-grasp pick and place queries, keyed by everything they
// depend on (query kind, arm, object, grasp, the quantized world), so the heuristic never recomputes a
// query it has answered, in any state with the same geometry.
#pragma once

#include <cstdint>
#include <map>
#include <tuple>

#include "reasoning/manipulation.h"

namespace htamp::reasoning {

struct QueryKey {
  int kind = 0;      // 0 pick, 1 place
  int arm = 0;
  int object = -1;
  int grasp = -1;
  uint64_t world = 0;  // WorldView::key() of the query's world

  bool operator<(const QueryKey& o) const {
    return std::tie(kind, arm, object, grasp, world) < std::tie(o.kind, o.arm, o.object, o.grasp, o.world);
  }
  uint64_t seed() const {
    uint64_t h = world ^ (static_cast<uint64_t>(kind) << 56) ^ (static_cast<uint64_t>(arm) << 48) ^
                 (static_cast<uint64_t>(object) << 24) ^ static_cast<uint64_t>(grasp + 1);
    h ^= h >> 31;
    h *= 0x7fb5d329728ea185ull;
    return h ^ (h >> 27);
  }
};

struct GeometryCache {
  std::map<QueryKey, PickMotion> picks;
  std::map<QueryKey, PlaceMotion> places;
  long hits = 0, misses = 0;

  void clear() {
    picks.clear();
    places.clear();
    hits = misses = 0;
  }
};

}  // namespace htamp::reasoning
