// The planners make_planner (baselines/planner.h) knows, by name: a header of its own so that a loader
// that only checks names (the experiment's `planners` key) needs nothing of the planners.
#pragma once

#include <string>
#include <vector>

namespace htamp::baselines {

const std::vector<std::string>& planner_names();  // "htamp", "ap1", "ap2"

}  // namespace htamp::baselines
