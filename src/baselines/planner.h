// One interface for the planners the harness compares — HTAMP (src/tamp), Ap1 and Ap2 (the paper's
// baselines): a problem in, the hybrid plan (htamp-plan v1) out, with the same time split and the same
// counters for every planner, so that differences in a table are the algorithms'.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "baselines/planner_names.h"

#include "reasoning/reachability.h"
#include "scene/problem.h"
#include "plan/plan.h"
#include "sim/verdict.h"
#include "tamp/htamp_planner.h"

namespace htamp::baselines {

// Wall-clock seconds. Planners without a part report 0 for it (Ap2 has no task planning).
struct PlannerTimes {
  double task = 0;       // symbolic search (and grounding)
  double reasoning = 0;  // geometric reasoning (grasps, placements, reachability)
  double motion = 0;     // motion planning (RRT-Connect queries; Ap2: the whole physics-based search)
  double total = 0;
  // Parts where the planner reports them (HTAMP), else 0: the grounding within `task`, and reachability,
  // spatial and manipulation reasoning within `reasoning`.
  double grounding = 0;
  double reachability = 0, spatial = 0, manipulation = 0;
};

struct PlannerCounters {
  long motion_planner_calls = -1;  // queries to a motion planner; -1: the planner does not report it
  int objects_moved = 0;           // distinct objects the plan moves on purpose (picked, or pushed by Ap2's plan)
  int replans = 0;                 // task-level re-plans or restarts after a failure
  long heuristic_evaluations = -1; // states evaluated by a task-level heuristic; -1: none
  long learned_facts = -1;         // facts learned from geometry (isCrit / UnReach / Infeas); -1: none
};

struct PlannerOutcome {
  enum class Status { Solved, NoPlan, Timeout, NotApplicable };
  Status status = Status::NoPlan;
  std::string message;
  std::vector<std::string> plan;   // symbolic actions
  plan::HybridPlan hybrid;
  PlannerTimes times;
  PlannerCounters counters;
  std::string details;             // one line of planner-specific statistics
  sim::VerdictThresholds thresholds;  // how the physics should judge this planner's plans
};

const char* status_name(PlannerOutcome::Status s);  // "solved" / "no-plan" / "timeout" / "not-applicable"

struct PlannerSettings {
  uint64_t seed = 1;
  double timeout = 60;       // s (HTAMP's limit; a safety valve for the budget-driven baselines); 0: none
  int trials = tamp::HtampOptions{}.max_trials;  // HTAMP's and Ap1's restarts (Ap1Options::restarts)
  long propagations = 6000;  // Ap2's budget
  double clearance = reasoning::MotionParams{}.clearance;  // m, HTAMP: the hand's clearance on straight motions
  std::FILE* log = nullptr;  // HTAMP: where its trials narrate (tamp::HtampOptions::log); null: silent
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual const char* name() const = 0;
  virtual PlannerOutcome solve(const scene::Problem& problem) = 0;
};

// "htamp", "ap1" or "ap2"; nullptr for an unknown name.
std::unique_ptr<Planner> make_planner(const std::string& name, const PlannerSettings& settings);

}  // namespace htamp::baselines
