// Motion planning for one YuMi arm among everything else in a CollisionWorld (the other arm, the body,
// obstacles, free objects; what the arm holds moves with it): RRT-Connect, shortcutting, and the
// collision-free path with its statistics or an honest failure with what blocked it.
//
// Header free of OMPL; the OMPL pieces (rrt_connect.h, ompl_arm_adapters.h) are internal.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "motion/edge_checker.h"

namespace htamp::motion {

struct MotionPlannerOptions {
  EdgeResolution resolution;  // the validation resolution of every segment (0.02 rad, 1 cm TCP)
  // States between the endpoints keep this clearance from obstacles, objects and the other arm (within the
  // arm and against the body: contact only), so that what a discrete check cannot see between its states
  // (grazing contacts) does not happen. Near an endpoint (clearance_relax_radius, max-norm rad) the clearance
  // asked is at most 90% of the endpoint's own, so endpoints closer than this to something remain usable.
  double clearance = 0.003;          // m
  double clearance_relax_radius = 0.05;
  // A held part stays within this tilt (rad) of upright along the path (or within its tilt at an endpoint,
  // if larger): RRT-Connect's joint-space paths otherwise turn carried parts over, and a part turned
  // through 90 deg or more slides millimetres in a friction grasp. Negative (the default): no limit. With
  // 0.5 rad the sweeps measured no gain open loop (results/htamp/tray_shelf/README.md), so it is off.
  double max_held_tilt = -1;
  double range = 0.5;         // rad, longest RRT-Connect extension (joint-space Euclidean)
  bool shortcut = true;
  int shortcut_attempts = 60;
};

struct MotionQuery {
  Arm arm = Arm::Left;
  ArmConfig start = ArmConfig::Zero(), goal = ArmConfig::Zero();
  uint64_t seed = 0;         // same seed, same world, same query: same path
  // RRT-Connect's budget in iterations (RrtConnectParams::max_iterations; 0 = unbounded): what makes the
  // answer independent of machine load. time_budget (s) stays as a safety valve; the shortcutting comes on
  // top, bounded by its attempts.
  unsigned iteration_budget = 0;
  double time_budget = 1.0;
};

enum class MotionStatus {
  Solved,
  InvalidStart,  // out of limits or in collision (see endpoint_report)
  InvalidGoal,
  Timeout,       // no path within the budget (see blockers)
};
const char* motion_status_name(MotionStatus status);

struct MotionStats {
  double planning_seconds = 0;  // RRT-Connect
  double shortcut_seconds = 0;
  long state_checks = 0;        // collision checks of single configurations
  long segment_checks = 0;      // straight segments validated
  unsigned tree_states = 0;
  unsigned iterations = 0;      // RRT-Connect's termination checks
  int raw_waypoints = 0, waypoints = 0;
  double raw_length = 0, length = 0;  // rad, joint-space
  int shortcuts_accepted = 0;
};

struct Blocker {
  collision::ObjectId object = collision::kNoObject;
  int hits = 0;  // collisions with it found while searching
};

struct MotionPlan {
  MotionStatus status = MotionStatus::Timeout;
  std::string message;              // why, for the non-solved statuses
  std::vector<ArmConfig> path;      // start .. goal, shortcut (empty unless Solved)
  std::vector<ArmConfig> raw_path;  // as RRT-Connect returned it
  MotionStats stats;
  // InvalidStart / InvalidGoal: everything the endpoint collides with (exact).
  collision::CollisionReport endpoint_report;
  // Timeout: objects hit during the search, movable ones first, each group by hits (most first);
  // robot_hits counts collisions with the robot itself. Indicative, not a proof of blockage.
  std::vector<Blocker> blockers;
  int robot_hits = 0;

  bool ok() const { return status == MotionStatus::Solved; }
};

class ArmMotionPlanner {
 public:
  // The world is borrowed and must outlive the planner; its arm is used as scratch during plan() and put
  // back to where it was before plan() returns.
  explicit ArmMotionPlanner(collision::CollisionWorld& world, MotionPlannerOptions options = {});

  MotionPlan plan(const MotionQuery& query);
  const MotionPlannerOptions& options() const { return options_; }

 private:
  collision::CollisionWorld* world_;
  MotionPlannerOptions options_;
};

// Names of a plan's blockers (movable first), or of its endpoint's collisions: HTAMP's feedback.
std::vector<std::string> blocking_names(const collision::CollisionWorld& world, const MotionPlan& plan);

}  // namespace htamp::motion
