// A JSON summary of a loaded problem (what `htamp check` prints): counts, objects with their supports,
// regions with their occupants and capacities, the reachability areas and the goal.
#pragma once

#include <nlohmann/json.hpp>

#include "scene/problem.h"

namespace htamp::scene {

nlohmann::json problem_summary(const Problem& problem);

}  // namespace htamp::scene
