// HTAMP end to end (paper Alg. 3): the symbolic task of the problem, FF's search (enforced hill-climbing,
// best-first fall-back) guided by the geometric heuristic (Alg. 2), motions planned lazily for the
// committed actions, restarts with freshly sampled geometry when a trial fails, and the hybrid plan —
// symbolic actions with their joint trajectories — for the MuJoCo executor (htamp-plan v1).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "geometry/robot_model.h"
#include "reasoning/reachability.h"
#include "scene/problem.h"
#include "plan/plan.h"
#include "tamp/hybrid_context.h"
#include "tamp/lazy_motion.h"

namespace htamp::tamp {

struct HtampOptions {
  uint64_t seed = 1;            // every random choice of every trial derives from it
  double timeout = 60;          // s for everything (0: none)
  // Restarts with resampled geometry (Alg. 3's Max; the paper uses 5). A hill-climbing trial whose sampled
  // geometry is a dead end ends within a second or two here, so more restarts cost little: at N = 20-25,
  // 20 solved 5 of 9 clutter runs that timed out with 5 (the last trial is the complete best-first search),
  // 40 solved 6 of the 9 failures of 120 unseen clutter runs with 20, and runs that need more plan in
  // trials 52-164 (docs/tamp.md): on the hardest scenes the restarts go on until the time limit.
  int max_trials = 200;
  // State updates per heuristic evaluation (Alg. 2's Max); a state still rejected after them counts as
  // a dead end. At least 4 per movable object: in clutter each learned isCrit fact is one update, and a
  // crowded table needs many before a relaxed plan passes (clutter-30 needed more than 20 in the start
  // state alone).
  int max_updates = 20;
  int max_updates_per_object = 4;
  int away_slots = 2;           // places per object to put it out of the way
  long max_plateau_evaluations = 400;  // a trial's hill-climbing gives up on larger plateaus
  // After fallback_after failed searches, the next reasoners keep the hand only fallback_clearance (m)
  // from neighbours instead of motion.clearance: the preferred clearance can close the only gap a grasp
  // has (the scene's witness needs none), and a plan that grazes beats no plan. A count, not a share of
  // max_trials: more restarts add trials at the fallback clearance, where the hard scenes are solved.
  int fallback_after = 10;
  double fallback_clearance = 0.0;
  std::string domain_file;      // default: domains/tabletop/htamp-domain.pddl
  reasoning::MotionParams motion;
  SlotParams slots;
  MotionSettings rrt;           // its seed is set per trial
  std::FILE* log = nullptr;     // each trial's narration (HtampContext::log); null: silent
};

struct HtampTimes {
  double grounding = 0, task = 0, reasoning = 0, motion = 0, total = 0;
  // The parts of `reasoning` (clock-measured in the reasoner): reachability (pick queries), spatial
  // (placement sampling), manipulation (place queries).
  double reachability = 0, spatial = 0, manipulation = 0;
};

struct HtampResult {
  enum class Status { Solved, NoPlan, Timeout };
  Status status = Status::NoPlan;
  std::string message;
  std::vector<std::string> plan;     // symbolic actions
  plan::HybridPlan hybrid;
  HtampTimes times;
  int trials = 0;
  long evaluated = 0, expanded = 0, rejected_transitions = 0;
  long heuristic_rejections = 0, cache_hits = 0, cache_misses = 0;
  long motion_queries = 0;  // RRT-Connect queries (cached answers not counted)
  long learned_facts = 0;   // facts the geometric heuristic learned (isCrit + UnReach + Infeas), all trials
  long lemmas = 0;          // of those, isCrit facts kept in the lemma store across states and trials
  int facts = 0, actions = 0;
};

const char* status_name(HtampResult::Status s);  // "solved" / "no-plan" / "timeout"

// Which arms reach each movable object at all (IK of some grasp, collisions ignored).
std::vector<std::array<bool, 2>> arm_reach(const scene::Problem& problem, const geometry::RobotModel& robot,
                                           const reasoning::MotionParams& params);

HtampResult solve_htamp(const scene::Problem& problem, const geometry::RobotModel& robot, const HtampOptions& options);

}  // namespace htamp::tamp
