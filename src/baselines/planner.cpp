#include "baselines/planner.h"

#include <cstdio>
#include <set>

#include "baselines/ap1_refine.h"
#include "baselines/ap2_kpiece.h"
#include "geometry/model_paths.h"
#include "geometry/robot_model.h"
#include "tamp/htamp_planner.h"

namespace htamp::baselines {
namespace {

int objects_named(const plan::HybridPlan& plan) {
  std::set<std::string> names;
  for (const plan::PlanStep& s : plan.steps)
    if (!s.object.empty()) names.insert(s.object);
  return static_cast<int>(names.size());
}

// The counters of a planner that picks and places (HTAMP, Ap1): every one it has.
PlannerCounters pick_place_counters(const plan::HybridPlan& plan, int replans, long motion_calls, long evaluations,
                                    long facts) {
  PlannerCounters c;
  c.objects_moved = objects_named(plan);
  c.replans = replans;
  c.motion_planner_calls = motion_calls;
  c.heuristic_evaluations = evaluations;
  c.learned_facts = facts;
  return c;
}

class HtampAdapter : public Planner {
 public:
  // The robot model is read once per planner, not once per problem solved.
  explicit HtampAdapter(const PlannerSettings& s)
      : settings_(s), robot_(geometry::RobotModel::from_urdf_file(geometry::default_urdf_path())) {}
  const char* name() const override { return "htamp"; }
  PlannerOutcome solve(const scene::Problem& problem) override {
    const geometry::RobotModel& robot = robot_;
    tamp::HtampOptions o;
    o.seed = settings_.seed;
    o.timeout = settings_.timeout;
    o.max_trials = settings_.trials;
    o.motion.clearance = settings_.clearance;
    o.log = settings_.log;
    const tamp::HtampResult r = tamp::solve_htamp(problem, robot, o);
    PlannerOutcome out;
    out.status = r.status == tamp::HtampResult::Status::Solved    ? PlannerOutcome::Status::Solved
                 : r.status == tamp::HtampResult::Status::Timeout ? PlannerOutcome::Status::Timeout
                                                                  : PlannerOutcome::Status::NoPlan;
    out.message = r.message;
    out.plan = r.plan;
    out.hybrid = r.hybrid;
    out.times = {r.times.grounding + r.times.task, r.times.reasoning, r.times.motion, r.times.total,
                 r.times.grounding, r.times.reachability, r.times.spatial, r.times.manipulation};
    out.counters = pick_place_counters(r.hybrid, std::max(0, r.trials - 1), r.motion_queries, r.evaluated,
                                       r.learned_facts);
    char line[320];
    std::snprintf(line, sizeof(line),
                  "task: %d facts, %d actions; trials %d; evaluated %ld, expanded %ld, heuristic updates %ld, "
                  "refused transitions %ld; cache %ld hits / %ld misses",
                  r.facts, r.actions, r.trials, r.evaluated, r.expanded, r.heuristic_rejections,
                  r.rejected_transitions, r.cache_hits, r.cache_misses);
    out.details = line;
    return out;
  }

 private:
  PlannerSettings settings_;
  geometry::RobotModel robot_;
};

class Ap1Adapter : public Planner {
 public:
  explicit Ap1Adapter(const PlannerSettings& s)
      : settings_(s), robot_(geometry::RobotModel::from_urdf_file(geometry::default_urdf_path())) {}
  const char* name() const override { return "ap1"; }
  PlannerOutcome solve(const scene::Problem& problem) override {
    Ap1Options o;
    o.seed = settings_.seed;
    o.timeout = settings_.timeout;
    o.restarts = settings_.trials;
    o.motion.clearance = settings_.clearance;
    o.log = settings_.log;
    const Ap1Result r = solve_ap1(problem, robot_, o);
    PlannerOutcome out;
    out.status = r.status;
    out.message = r.message;
    out.plan = r.plan;
    out.hybrid = r.hybrid;
    out.times = r.times;
    out.counters = pick_place_counters(r.hybrid, r.replans + r.restarts, r.motion_queries, r.evaluated,
                                       r.learned_facts);
    char line[320];
    std::snprintf(line, sizeof(line), "ap1: %ld task plans, %d re-plans after refinement failures, %d restarts",
                  r.task_plans, r.replans, r.restarts);
    out.details = line;
    return out;
  }

 private:
  PlannerSettings settings_;
  geometry::RobotModel robot_;
};

class Ap2Adapter : public Planner {
 public:
  explicit Ap2Adapter(const PlannerSettings& s)
      : settings_(s), robot_(geometry::RobotModel::from_urdf_file(geometry::default_urdf_path())) {}
  const char* name() const override { return "ap2"; }
  PlannerOutcome solve(const scene::Problem& problem) override {
    Ap2Options o;
    o.seed = settings_.seed;
    o.timeout = settings_.timeout;
    o.max_propagations = settings_.propagations;
    const Ap2Result r = solve_ap2(problem, robot_, o);
    PlannerOutcome out;
    out.status = r.status;
    out.message = r.message;
    out.plan = r.plan;
    out.hybrid = r.hybrid;
    out.times = {0, 0, r.planning_time, r.planning_time};
    out.counters.motion_planner_calls = r.status == Ap2Result::Status::NotApplicable ? 0 : 1;
    out.counters.objects_moved = r.status == Ap2Result::Status::Solved ? r.objects_pushed + 1 : 0;
    out.thresholds = ap2_thresholds();
    char line[320];
    std::snprintf(line, sizeof(line),
                  "ap2: %ld propagations (%.0f per second), %ld grasp tests, %ld tree motions, closest %.3f m, "
                  "%d reachable grasps (fewest objects in the hand's way: %d)",
                  r.propagations, r.propagations_per_second, r.grasp_tests, r.tree_motions, r.best_goal_distance,
                  r.reachable_grasps, r.least_in_the_way);
    out.details = line;
    std::string invalid;
    for (int v = 1; v < kViolationKinds; ++v)
      invalid += (v > 1 ? ", " : "") + std::string(violation_name(static_cast<Violation>(v))) + " " +
                 std::to_string(r.violations[v]);
    out.details += "\nap2: invalid propagations by first violation: " + invalid;
    return out;
  }

 private:
  PlannerSettings settings_;
  geometry::RobotModel robot_;
};

}  // namespace

const char* status_name(PlannerOutcome::Status s) {
  switch (s) {
    case PlannerOutcome::Status::Solved: return "solved";
    case PlannerOutcome::Status::NoPlan: return "no-plan";
    case PlannerOutcome::Status::Timeout: return "timeout";
    case PlannerOutcome::Status::NotApplicable: return "not-applicable";
  }
  return "?";
}

std::unique_ptr<Planner> make_planner(const std::string& name, const PlannerSettings& settings) {
  if (name == "htamp") return std::make_unique<HtampAdapter>(settings);
  if (name == "ap1") return std::make_unique<Ap1Adapter>(settings);
  if (name == "ap2") return std::make_unique<Ap2Adapter>(settings);
  return nullptr;
}

}  // namespace htamp::baselines
