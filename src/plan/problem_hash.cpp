#include "plan/problem_hash.h"

#include "core/fingerprint.h"
#include "scene/problem_yaml.h"

namespace htamp::plan {

std::string problem_hash(const scene::Problem& problem) {
  scene::Problem canonical = problem;
  canonical.source.clear();  // where it was read from does not change the scene
  return fnv1a64_fingerprint(scene::write_problem_yaml(canonical));
}

}  // namespace htamp::plan
