// A fingerprint of a problem, written into every plan so the executor can refuse a plan made for another
// scene (or for an edited version of the same file).
#pragma once

#include <string>

#include "scene/problem.h"

namespace htamp::plan {

// "fnv1a64:<16 hex digits>" of the problem's canonical YAML (scene::write_problem_yaml), so it depends on
// what the problem says, not on how its file was formatted.
std::string problem_hash(const scene::Problem& problem);

}  // namespace htamp::plan
