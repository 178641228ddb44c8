#include "sim/problem_hash.h"

#include <cstdint>
#include <cstdio>

#include "scene/problem_yaml.h"

namespace htamp::sim {

std::string problem_hash(const scene::Problem& problem) {
  scene::Problem canonical = problem;
  canonical.source.clear();  // where it was read from does not change the scene
  const std::string text = scene::write_problem_yaml(canonical);
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[32];
  std::snprintf(out, sizeof(out), "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace htamp::sim
