// Lazy motion planning (paper section 7, Alg. 3): only the actions the search commits to are turned into
// motions, in the realized world of the committed path (real arm configurations, the grasp held). Move and
// MoveHolding get an RRT-Connect path to the configuration the reasoner finds; PickUp and PutDown their
// straight approach, lift, descent and retreat (PutDown then returns the arm home). A failure refuses the
// transition with facts for the source state — isCrit(o, Q') for movable objects in the way, else
// UnReach(arm, Q') (Infeas(Pos', o) for a placement that no longer works) — and the search resumes.
#pragma once

#include <array>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "motion/arm_motion_planner.h"
#include "plan/plan.h"
#include "tamp/hybrid_context.h"
#include "task/search.h"

namespace htamp::tamp {

struct MotionSettings {
  // Per RRT-Connect query: the iteration budget decides (same seed, same plan, whatever the machine load);
  // the time budget is only a safety valve far above what the iterations take. Measured on clutter 15/20
  // (192 solved queries): median 22 iterations, 99th percentile 5.9k, max 6.9k; the former 0.3 s budget
  // allowed 8-9k iterations on this machine under load.
  unsigned iteration_budget = 8000;
  double time_budget = 30.0;       // s: only a safety valve (a loaded machine reached 3 s before 8000 iterations)
  uint64_t seed = 1;
  double free_joint_speed = 0.8;   // rad/s, free motions
  double slow_joint_speed = 0.35;  // rad/s, approach, lift, descent, retreat
  // rad/s, free motions carrying an object: at the corners of a faster joint-space path the friction grasp
  // lets the part turn in the hand by several degrees (tray/shelf: A and C set down tilted).
  double held_joint_speed = 0.4;
  // m a carrying arm and its part keep from everything between the endpoints, when such a path exists
  // (else the planner's own 3 mm): a carry follows its path a few millimetres off in physics (the wrist
  // lags, the part sways in the grasp), and a carried part that brushes a standing one tips it. That
  // query gets a quarter of the iteration budget: where no roomy path exists it costs little.
  double held_clearance = 0.008;
  // Movable objects shrink by this much in the free-motion (RRT-Connect) scene. Less than the reasoning's
  // MotionParams::object_shrink: a free motion that grazes a neighbour slides along it and drags or tips
  // it in physics.
  double object_shrink = 0.0;
};

struct ValidatorStats {
  long transitions = 0, refused = 0, rrt_queries = 0, rrt_failures = 0;
  double rrt_seconds = 0;
  long rrt_iterations = 0;
};

class LazyMotionValidator : public task::TransitionValidator {
 public:
  // The robot model must outlive the validator. Registers the initial state's realized world.
  LazyMotionValidator(HtampContext& context, const geometry::RobotModel& robot, const task::State& initial,
                      const MotionSettings& settings);
  task::TransitionCheck check(const task::State& from, task::ActionId action, const task::State& to) override;

  // The executable steps of an accepted transition (nullptr if never accepted from that state).
  const std::vector<plan::PlanStep>* steps(const task::State& from, task::ActionId action) const;
  const ValidatorStats& stats() const { return stats_; }

 private:
  struct Outcome {
    bool ok = false;
    std::vector<std::optional<task::FactId>> facts;  // when refused
    std::vector<plan::PlanStep> steps;
    Realized next;
  };
  Outcome realize(const Realized& r, const ActionRef& a, const std::string& label);
  // One per action kind, into `out` (which starts as r): false when refused, with what was learned in
  // out.facts.
  bool realize_move(const Realized& r, const ActionRef& a, const std::string& label, Outcome& out);
  bool realize_retreat(const Realized& r, const ActionRef& a, const std::string& label, Outcome& out);
  bool realize_pickup(const Realized& r, const ActionRef& a, const std::string& label, Outcome& out);
  bool realize_move_holding(const Realized& r, const ActionRef& a, const std::string& label, Outcome& out);
  bool realize_put_down(const Realized& r, const ActionRef& a, const std::string& label, Outcome& out);
  // The grasps a Move tries at `at` in `w`, in order: those that also place the object elsewhere first.
  std::vector<int> move_grasp_order(const WorldView& w, const ActionRef& a, const Pose& at);
  // isCrit(b, object, slot) for each movable blocker b other than the object; UnReach if none.
  void crit_or_unreach(const std::vector<std::string>& blockers, int arm, int object, int slot, Outcome& out) const;
  // A pick of `object` at `at` with one of `grasps` that meets something hard in `w` but nothing hard with
  // the other arm at home: the other arm's posture is in the way, which says nothing lasting (not learned).
  bool other_arm_in_the_way(const WorldView& w, geometry::Arm arm, int object, const Pose& at, const std::vector<int>& grasps);
  bool held_goal(int object) const;  // a (holding ?arm object) goal names it
  // RRT-Connect in the realized world; nullopt on failure with the movable blockers in `blockers`.
  std::optional<std::vector<ArmConfig>> plan_free(const Realized& r, int arm, const ArmConfig& goal,
                                                  std::vector<std::string>& blockers, bool& robot_blocked);
  std::optional<std::vector<ArmConfig>> plan_free_uncached(const Realized& r, int arm, const ArmConfig& goal,
                                                           std::vector<std::string>& blockers, bool& robot_blocked);
  void prepare_scene(const Realized& r);

  struct RrtKey {
    int arm = 0;
    uint64_t world = 0;
    std::array<int64_t, 7> start{}, goal{};
    std::array<int, 4> held{};
    bool operator<(const RrtKey& o) const {
      return std::tie(arm, world, start, goal, held) < std::tie(o.arm, o.world, o.start, o.goal, o.held);
    }
  };
  struct RrtAnswer {
    std::optional<std::vector<ArmConfig>> path;
    std::vector<std::string> blockers;
    bool robot = false;
  };
  std::map<RrtKey, RrtAnswer> rrt_cache_;

  HtampContext& ctx_;
  MotionSettings settings_;
  scene::CollisionScene scene_;
  std::map<std::pair<std::vector<uint64_t>, task::ActionId>, std::vector<plan::PlanStep>> steps_;
  ValidatorStats stats_;
};

// The hybrid plan of a validated action sequence from `start`: each accepted transition's steps in order
// (auxiliary actions add none), then a short hold. nullopt when a transition was never accepted. `names`
// (optional) receives the symbolic actions.
std::optional<plan::HybridPlan> replay_hybrid_plan(const scene::Problem& problem, const task::Task& task,
                                                  const LazyMotionValidator& validator, const task::State& start,
                                                  const std::vector<task::ActionId>& plan,
                                                  std::vector<std::string>* names = nullptr);

}  // namespace htamp::tamp
