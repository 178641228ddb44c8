// The benchmark's witnessed clutter (htamp generate clutter, the sweeps' clutter groups): the default
// witness options, and each witness also judged in MuJoCo. It lives here, above both the planner and the
// simulation, so that the planner's library does not link the physics.
#pragma once

#include <string>

#include "plan/plan.h"
#include "scene/problem.h"
#include "tamp/clutter_witness.h"

namespace htamp::harness {

// The MuJoCo executor's full verdict (goal holds, no collateral damage) on a witness: "" when it
// succeeds, else the first reason ("in MuJoCo: ...").
std::string physics_failure(const scene::Problem& problem, const plan::HybridPlan& plan);

tamp::WitnessedClutterOptions witnessed_clutter_options();

}  // namespace htamp::harness
