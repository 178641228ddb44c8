// Ap1, the paper's first baseline (Srivastava et al. 2014, "Combined task and motion planning through an
// extensible planner-independent interface layer"), on HTAMP's own primitives: FF plans the task on the
// same domain with no geometry in its heuristic (optimistic: nothing is in the way); the plan is refined
// action by action — grasps, placements and RRT-Connect motions from the same reasoning and motion
// layers, which resample their continuous choices before they give up; when an action cannot be refined,
// the interface layer states why in facts (isCrit for the movable objects in the way, else UnReach or
// Infeas) added to the state where refinement stopped, and FF re-plans from there, the refined prefix
// kept. A refusal that teaches nothing new, or a re-plan that finds no plan, restarts from the initial
// state with freshly sampled geometry. docs/baselines.md says what was chosen where the paper is silent.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "baselines/planner.h"
#include "geometry/robot_model.h"
#include "reasoning/reachability.h"
#include "scene/problem.h"
#include "tamp/hybrid_context.h"
#include "tamp/lazy_motion.h"

namespace htamp::baselines {

struct Ap1Options {
  uint64_t seed = 1;     // every random choice derives from it
  double timeout = 60;   // s for everything (0: none)
  int restarts = 20;     // from the initial state, each with freshly sampled geometry
  int max_replans = 200; // per restart: re-plans after refinement failures before it restarts
  std::string domain_file;  // default: domains/tabletop/htamp-domain.pddl
  reasoning::MotionParams motion;
  tamp::SlotParams slots;
  tamp::MotionSettings rrt;  // its seed is set per restart
  std::FILE* log = nullptr;  // what refinement learns and validates; null: silent
};

struct Ap1Result {
  PlannerOutcome::Status status = PlannerOutcome::Status::NoPlan;
  std::string message;
  std::vector<std::string> plan;  // symbolic actions
  plan::HybridPlan hybrid;
  PlannerTimes times;
  int restarts = 0;            // restarts after the first attempt
  int replans = 0;             // task re-plans after refinement failures, over all restarts
  long task_plans = 0;         // FF searches run
  long evaluated = 0;          // states FF evaluated, over all searches
  long motion_queries = 0;     // RRT-Connect queries (cached answers not counted)
  long learned_facts = 0;      // facts the interface layer added (isCrit + UnReach + Infeas)
  std::vector<std::string> obstructions;  // the learned facts, by name, in the order learned
};

Ap1Result solve_ap1(const scene::Problem& problem, const geometry::RobotModel& robot, const Ap1Options& options);

}  // namespace htamp::baselines
