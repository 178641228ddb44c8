// Stacking and hand-over symbols of the HTAMP task (paper section 4.2, Stack / UnStack; section 1.1's
// shared middle region), added to the symbolic task only where a goal or the scene needs them, so that
// problems without `(on X Y)` goals, stacked objects or a declared shared region (Acc_m) ground exactly
// as before:
//  * an `(on X Y)` goal gets one OnTop slot of X per reference slot of Y (Y's goal slots, else its
//    initial one), allowed by the stacking rule (scene::stacking_allowed) and by the region Y stands in
//    (`stacking: false` forbids it); the goal is their disjunction. An object that starts on another
//    one has an initial slot on top of it.
//  * each declared shared area (Problem::reach.both) is a zone that holds one object at a time; an object
//    whose goal slots are served only by arms that do not reach it at the start gets one Handover slot
//    per zone, reachable by both arms, and as many away slots again for the arms that get it there.
//    Objects that start inside a zone occupy it.
//  * in such hand-over scenes a goal slot's configuration symbols are those of the arms that reach the
//    object standing in the goal region (IK at its centre), not those reaching it at the start.
#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "geometry/ik.h"
#include "geometry/robot_model.h"
#include "scene/grasps.h"
#include "scene/problem.h"
#include "tamp/symbolic_task.h"

namespace htamp::tamp {

struct OnGoal {
  std::string top, bottom;
  SourceLocation where;
};

// Does `arm` reach `object` standing at `at` with one of its candidate grasps (IK only, collisions ignored)?
bool arm_reaches_pose(const geometry::IkSolver& ik, geometry::Arm arm, const scene::Pose& at,
                      const std::vector<scene::Grasp>& grasps);

// For hand-over scenes (a declared shared area): per (movable object, region named by a goal), the arms
// reaching the object standing at the region's centre. Empty for other problems.
std::map<std::pair<int, std::string>, std::array<bool, 2>> goal_region_reach(const scene::Problem& problem,
                                                                             const geometry::RobotModel& robot);

// Adds OnTop, Handover slots and zones to `t` (whose initial, goal and away slots exist), sets slot arms,
// and returns the PDDL init facts they need; appends the `on` goals to `goal_parts`. Throws InputError for an
// `on` goal that no slot can satisfy (stacking rule, region forbids stacking, unknown object).
std::string add_stacking_symbols(const scene::Problem& problem, SymbolicTask& t, const std::vector<OnGoal>& on_goals,
                                 const std::vector<std::array<bool, 2>>& reaches, const SymbolicOptions& options,
                                 std::vector<std::string>& goal_parts);

// The zone (index in SymbolicTask::zones) whose rectangle contains the point, or -1.
int zone_at(const scene::Problem& problem, const SymbolicTask& t, const Eigen::Vector2d& xy);

}  // namespace htamp::tamp
