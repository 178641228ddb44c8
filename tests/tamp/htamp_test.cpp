// HTAMP end to end on real scenes, judged by the MuJoCo physics: the scripted pick-and-place scenes are
// solved (a goal slot sampled in the region, motions planned lazily), the plan executed in MuJoCo puts
// the object in the goal region (the verdict comes from the simulated world), the same seed gives the same
// plan; on the clutter scene the geometric heuristic (Alg. 2) learns isCrit facts naming ring blockers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../yumi_model.h"
#include "scene/clutter.h"
#include "script/pick_place.h"
#include "plan/plan_json.h"
#include "sim/plan_runner.h"
#include "tamp/geometric_checker.h"
#include "tamp/htamp_planner.h"
#include "task/checked_heuristic.h"
#include "task/ff_heuristic.h"
#include "task/successor.h"

namespace htamp::tamp {
namespace {

using htamp::testing::yumi;

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

// The scripted pick-and-place scene 1, planned with seed 1.
struct PickPlaceRun {
  script::PickPlaceScene s = script::make_pick_place_scene(1);
  HtampOptions o;
  HtampResult r = solve_htamp(s.problem, yumi(), o);
};

TEST(Htamp, PickPlaceIsSolvedAndHoldsInPhysics) {
  const PickPlaceRun run;
  const script::PickPlaceScene& s = run.s;
  const HtampResult& r = run.r;
  ASSERT_EQ(r.status, HtampResult::Status::Solved) << r.message;
  ASSERT_EQ(r.plan.size(), 4u);
  EXPECT_TRUE(starts_with(r.plan[0], "(move rarm"));
  EXPECT_TRUE(starts_with(r.plan[1], "(pickup rarm a"));
  EXPECT_TRUE(starts_with(r.plan[2], "(moveholding rarm a"));
  EXPECT_TRUE(starts_with(r.plan[3], "(putdown rarm a"));
  // The plan round-trips through its JSON form, and the physics says the goal holds.
  const plan::HybridPlan plan = plan::parse_plan_json(plan::plan_to_json(r.hybrid), "plan.json");
  sim::PlanRunner runner(s.problem, sim::RunOptions{});
  const sim::Verdict v = runner.run(plan, "plan.json");
  EXPECT_TRUE(v.goal_met);
  EXPECT_TRUE(v.success()) << sim::verdict_to_json(v);
}

// Free motions carrying an object keep to MotionSettings::held_joint_speed, slower than the empty arm's:
// a friction grasp lets a part turn in the hand at the corners of a fast joint-space path.
TEST(Htamp, CarriedObjectsMoveAtTheHeldSpeed) {
  const PickPlaceRun run;
  const HtampOptions& o = run.o;
  const HtampResult& r = run.r;
  ASSERT_EQ(r.status, HtampResult::Status::Solved) << r.message;
  ASSERT_LT(o.rrt.held_joint_speed, o.rrt.free_joint_speed);
  double carried_peak = 0, free_peak = 0;
  for (const plan::PlanStep& step : r.hybrid.steps) {
    if (step.kind != plan::StepKind::Trajectory) continue;
    const bool carry = starts_with(step.action, "(moveholding") && !step.object.empty();
    const bool free = starts_with(step.action, "(move ");
    for (size_t i = 1; i < step.times.size(); ++i)
      for (size_t j = 0; j < step.positions[i].size(); ++j) {
        const double v = std::abs(step.positions[i][j] - step.positions[i - 1][j]) / (step.times[i] - step.times[i - 1]);
        if (carry) carried_peak = std::max(carried_peak, v);
        if (free) free_peak = std::max(free_peak, v);
      }
  }
  // The carry's free motion reaches its limit (the descent at the end is slower still); the empty arm's is faster.
  EXPECT_GT(carried_peak, 0.5 * o.rrt.held_joint_speed);
  EXPECT_LE(carried_peak, o.rrt.held_joint_speed * 1.02);
  EXPECT_GT(free_peak, o.rrt.held_joint_speed * 1.02);
}

TEST(Htamp, SameSeedSamePlan) {
  const script::PickPlaceScene s = script::make_pick_place_scene(3);
  HtampOptions o;
  o.seed = 7;
  const HtampResult a = solve_htamp(s.problem, yumi(), o);
  const HtampResult b = solve_htamp(s.problem, yumi(), o);
  ASSERT_EQ(a.status, HtampResult::Status::Solved);
  EXPECT_EQ(a.plan, b.plan);
  EXPECT_EQ(plan::plan_to_json(a.hybrid), plan::plan_to_json(b.hybrid));
}

TEST(Htamp, HeuristicLearnsThatTheRingBlocksTheTarget) {
  scene::ClutterParams cp;
  cp.objects = 15;
  cp.seed = 1;
  const scene::ClutterScene cs = scene::generate_clutter(cp);
  const reasoning::MotionParams mp;
  const auto reaches = arm_reach(cs.problem, yumi(), mp);
  const SymbolicTask sym = build_symbolic_task(cs.problem, reaches, SymbolicOptions{});
  const TaskGeometry g(sym);
  reasoning::Reasoner reasoner(cs.problem, yumi(), mp, 1);
  reasoner.set_arm_reach(reaches);
  SlotTable slots(g, cs.problem, SlotParams{});
  HtampContext ctx{cs.problem, g, reasoner, slots, {}, {}};
  GeometricChecker checker(ctx);
  task::FfHeuristic ff(sym.task);
  task::CheckedRelaxedPlanHeuristic h(sym.task, ff, checker, 20);
  const task::State start = task::initial_state(sym.task);
  // Without geometry: Move, PickUp and the goal's auxiliary disjunct (either arm may hold it).
  EXPECT_EQ(ff.evaluate(start).h, 3);
  const task::Evaluation e = h.evaluate(start);
  ASSERT_FALSE(e.learned_facts.empty());
  bool ring_blocks_target = false;
  for (task::FactId f : e.learned_facts) {
    const std::string n = sym.task.fact_name(f);
    for (const std::string& b : cs.ring)
      if (n == "(iscrit " + b + " q-red-l)" || n == "(iscrit " + b + " q-red-r)") ring_blocks_target = true;
  }
  EXPECT_TRUE(ring_blocks_target);
  EXPECT_GT(checker.stats().iscrit, 0);
}

// Pick-place scene 1 with its goal region moved out of both arms' reach: the reasoning finds no placement.
script::PickPlaceScene unreachable_goal_scene() {
  script::PickPlaceScene s = script::make_pick_place_scene(1);
  scene::Region& goal = s.problem.regions.front();
  goal.pose.translation().x() = 0.74;
  goal.pose.translation().y() = 0.45;
  goal.size = Eigen::Vector2d(0.04, 0.04);
  return s;
}

TEST(Htamp, UnreachableGoalIsNoPlan) {
  const script::PickPlaceScene s = unreachable_goal_scene();
  HtampOptions o;
  o.max_trials = 2;
  o.timeout = 20;
  const HtampResult r = solve_htamp(s.problem, yumi(), o);
  EXPECT_EQ(r.status, HtampResult::Status::NoPlan);
}

// The fallback clearance comes after a count of failed searches, not a share of the trials: more restarts
// add trials at the fallback clearance. The unreachable goal fails every trial's search.
TEST(Htamp, FallbackClearanceAfterACountOfFailedSearches) {
  const script::PickPlaceScene s = unreachable_goal_scene();
  HtampOptions o;
  o.max_trials = 6;
  o.timeout = 20;
  o.fallback_after = 1;
  char* text = nullptr;
  size_t size = 0;
  o.log = open_memstream(&text, &size);
  ASSERT_NE(o.log, nullptr);
  const HtampResult r = solve_htamp(s.problem, yumi(), o);
  std::fclose(o.log);
  const std::string log(text, size);
  std::free(text);
  EXPECT_EQ(r.status, HtampResult::Status::NoPlan);
  EXPECT_NE(log.find("trial 1: "), std::string::npos);
  auto clearance_of = [&](int trial) {
    const size_t at = log.find("trial " + std::to_string(trial) + ": ");
    if (at == std::string::npos) return std::string("missing");
    const size_t end = log.find('\n', at);
    const std::string line = log.substr(at, end - at);
    const size_t c = line.find("clearance ");
    return c == std::string::npos ? std::string("none") : line.substr(c + 10);
  };
  EXPECT_EQ(clearance_of(1), "4.0 mm");
  EXPECT_EQ(clearance_of(2), "0.0 mm");
  EXPECT_EQ(clearance_of(6), "0.0 mm");
}

}  // namespace
}  // namespace htamp::tamp
