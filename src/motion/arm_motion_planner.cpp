#include "motion/arm_motion_planner.h"

#include <algorithm>
#include <memory>

#include <ompl/base/SpaceInformation.h>

#include "core/stopwatch.h"
#include "motion/ompl_arm_adapters.h"
#include "motion/rrt_connect.h"
#include "motion/shortcut.h"

namespace htamp::motion {

namespace ob = ompl::base;

namespace {

std::vector<double> to_vector(const ArmConfig& q) { return std::vector<double>(q.data(), q.data() + q.size()); }

// Puts the world's arm back where it was, however plan() returns.
class RestoreArm {
 public:
  RestoreArm(collision::CollisionWorld& world, Arm arm)
      : world_(world), arm_(arm), q_(world.robot_state().q(arm)),
        gripper_(world.robot_state().gripper[geometry::arm_index(arm)]) {}
  ~RestoreArm() { world_.set_arm(arm_, q_, gripper_); }
  RestoreArm(const RestoreArm&) = delete;
  RestoreArm& operator=(const RestoreArm&) = delete;

 private:
  collision::CollisionWorld& world_;
  Arm arm_;
  ArmConfig q_;
  double gripper_;
};

}  // namespace

const char* motion_status_name(MotionStatus status) {
  switch (status) {
    case MotionStatus::Solved: return "solved";
    case MotionStatus::InvalidStart: return "invalid-start";
    case MotionStatus::InvalidGoal: return "invalid-goal";
    case MotionStatus::Timeout: return "timeout";
  }
  return "?";
}

ArmMotionPlanner::ArmMotionPlanner(collision::CollisionWorld& world, MotionPlannerOptions options)
    : world_(&world), options_(options) {}

MotionPlan ArmMotionPlanner::plan(const MotionQuery& query) {
  MotionPlan out;
  const RestoreArm restore(*world_, query.arm);
  const geometry::ArmChain& chain = world_->model().arm(query.arm);
  ArmStateChecker states(*world_, query.arm, options_.clearance);
  states.relax_clearance_near(query.start, query.goal, options_.clearance_relax_radius);
  if (options_.max_held_tilt >= 0) states.limit_held_tilt(options_.max_held_tilt, query.start, query.goal);
  const geometry::ArmKinematics kin(world_->model(), query.arm);
  EdgeChecker edges(states, kin, options_.resolution);
  auto finish_stats = [&] {
    out.stats.state_checks = states.checks();
    out.stats.segment_checks = edges.segments();
  };

  // Endpoints first: a bad one is reported with everything it touches, not as a search failure.
  auto endpoint_ok = [&](const ArmConfig& q, MotionStatus bad, const char* which) {
    for (int k = 0; k < geometry::kArmDof; ++k)
      if (q[k] < chain.lower[k] || q[k] > chain.upper[k]) {
        out.status = bad;
        out.message = std::string(which) + " configuration outside the limits of joint " + std::to_string(k + 1) +
                      " (chain order)";
        return false;
      }
    world_->set_arm(query.arm, q);
    out.endpoint_report = world_->check_arm(query.arm, collision::QueryMode::AllObjects);
    if (!out.endpoint_report.collision) return true;
    out.status = bad;
    out.message = std::string(which) + " configuration in collision (" + world_->describe(out.endpoint_report) + ")";
    return false;
  };
  if (!endpoint_ok(query.start, MotionStatus::InvalidStart, "start") ||
      !endpoint_ok(query.goal, MotionStatus::InvalidGoal, "goal")) {
    finish_stats();
    return out;
  }

  const Stopwatch planning;
  if (edges.valid(query.start, query.goal)) {  // the straight segment needs no search
    out.raw_path = {query.start, query.goal};
  } else {
    auto si = std::make_shared<ob::SpaceInformation>(make_arm_space(chain));
    si->setStateValidityChecker(std::make_shared<ArmValidityChecker>(si, states));
    si->setMotionValidator(std::make_shared<ArmMotionValidator>(si, edges));
    si->setup();
    RrtConnectParams params;
    params.seed = query.seed;
    params.max_iterations = query.iteration_budget;
    params.time_budget = std::max(0.0, query.time_budget - planning.seconds());
    params.range = options_.range;
    const RrtConnectResult r = plan_rrt_connect(si, to_vector(query.start), to_vector(query.goal), params);
    out.stats.tree_states = r.tree_states;
    out.stats.iterations = r.iterations;
    if (!r.solved) {
      out.stats.planning_seconds = planning.seconds();
      out.status = MotionStatus::Timeout;
      out.message = "no path found within " + std::to_string(r.iterations) + " iterations, " +
                    std::to_string(r.seconds) + " s (" + std::to_string(r.tree_states) + " tree states)";
      for (const auto& [id, hits] : states.object_hits()) out.blockers.push_back({id, hits});
      std::sort(out.blockers.begin(), out.blockers.end(), [&](const Blocker& a, const Blocker& b) {
        const bool am = world_->object_kind(a.object) == collision::ObjectKind::Movable;
        const bool bm = world_->object_kind(b.object) == collision::ObjectKind::Movable;
        if (am != bm) return am;
        if (a.hits != b.hits) return a.hits > b.hits;
        return a.object < b.object;
      });
      out.robot_hits = states.robot_hits();
      finish_stats();
      return out;
    }
    for (const auto& v : r.path) out.raw_path.push_back(Eigen::Map<const ArmConfig>(v.data()));
  }
  out.stats.planning_seconds = planning.seconds();

  const Stopwatch shortcutting;
  out.path = out.raw_path;
  if (options_.shortcut) {
    ShortcutOptions so;
    so.attempts = options_.shortcut_attempts;
    so.seed = query.seed ^ 0x5ca1ab1eULL;
    out.stats.shortcuts_accepted = shortcut_path(out.path, edges, so).accepted;
  }
  out.stats.shortcut_seconds = shortcutting.seconds();
  out.stats.raw_waypoints = static_cast<int>(out.raw_path.size());
  out.stats.waypoints = static_cast<int>(out.path.size());
  out.stats.raw_length = path_length(out.raw_path);
  out.stats.length = path_length(out.path);
  out.status = MotionStatus::Solved;
  finish_stats();
  return out;
}

std::vector<std::string> blocking_names(const collision::CollisionWorld& world, const MotionPlan& plan) {
  if (plan.endpoint_report.collision) return world.names(plan.endpoint_report);
  std::vector<std::string> out;
  for (const Blocker& b : plan.blockers) out.push_back(world.object_name(b.object));
  return out;
}

}  // namespace htamp::motion
