// Execution monitoring: the scripted pick-and-place made for an object's planned pose, run where the object
// really stands a few millimetres off. Open loop the error reaches the goal; monitored, the pick is
// re-planned from the object's true pose and the place from its true pose in the hand, so the object ends
// where the unperturbed run puts it. An object too far off keeps the open-loop motion, and says why.
#include <gtest/gtest.h>

#include "sim/execution_monitor.h"
#include "script/pick_place.h"
#include "sim/plan_runner.h"
#include "plan/problem_hash.h"
#include "script/rrt_free_motion.h"
#include "../yumi_model.h"

namespace htamp::sim {
namespace {

using htamp::testing::yumi;

struct Scripted {
  script::PickPlaceScene scene;
  plan::HybridPlan plan;
};

Scripted scripted(uint64_t seed) {
  Scripted s{script::make_pick_place_scene(seed), {}};
  script::PickPlaceOptions o;
  o.seed = seed;
  script::RrtFreeMotion motion(s.scene.problem, yumi(), seed);
  o.motion_planner = &motion;
  const script::PickPlaceScript script = script::script_pick_place(s.scene.problem, s.scene.object, s.scene.goal_region, s.scene.arm, yumi(), o);
  EXPECT_TRUE(script.ok) << script.message;
  s.plan = script.plan;
  return s;
}

// The object moved by `local` in its own frame (the plan still believes it stands where it did).
scene::Problem shifted(const scene::Problem& p, const std::string& object, const Eigen::Vector3d& local) {
  scene::Problem q = p;
  scene::MovableObject* m = q.find_movable(object);
  m->pose.translation() += m->pose.linear() * local;
  return q;
}

struct Outcome {
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  bool success = false;
  std::vector<MonitorCorrection> corrections;
};

// Runs `plan` (made for `planned`) in the world `actual`, monitored or not; where the object ends.
Outcome run(const scene::Problem& planned, const scene::Problem& actual, plan::HybridPlan plan, const std::string& object,
            bool monitored) {
  plan.problem.hash = plan::problem_hash(actual);  // this plan, in a world where the object stands elsewhere
  ExecutionMonitor monitor(yumi(), planned, plan);
  RunOptions ro;
  if (monitored) ro.execution.monitor = &monitor;
  PlanRunner runner(actual, ro);
  const Verdict v = runner.run(plan, "pick-place");
  Outcome o;
  o.success = v.success();
  for (const ObjectOutcome& ov : v.objects)
    if (ov.name == object) o.end = ov.end;
  o.corrections = monitor.corrections();
  return o;
}

TEST(ExecutionMonitor, FindsThePickAndThePlaceOfAScriptedPlan) {
  const Scripted s = scripted(1);
  ExecutionMonitor monitor(yumi(), s.scene.problem, s.plan);
  const std::string summary = monitor.summary();
  EXPECT_EQ(summary.find("nothing"), std::string::npos) << summary;
  // Unperturbed, the monitor measures the pick and the place and finds them where planned (sub-millimetre).
  const Outcome o = run(s.scene.problem, s.scene.problem, s.plan, s.scene.object, true);
  EXPECT_TRUE(o.success);
  ASSERT_EQ(o.corrections.size(), 2u);
  EXPECT_FALSE(o.corrections[0].place);
  EXPECT_TRUE(o.corrections[1].place);
  EXPECT_LT(o.corrections[0].shift, 1e-3);
}

TEST(ExecutionMonitor, APickOffByMillimetresEndsWhereThePlanPutsIt) {
  const Scripted s = scripted(1);
  const Outcome reference = run(s.scene.problem, s.scene.problem, s.plan, s.scene.object, false);
  ASSERT_TRUE(reference.success);
  double open_loop_worst = 0;
  // Along each of the object's axes: one of them is the fingers' closing axis (closing centres the object
  // there), the other is not (open loop, the error rides along to the goal).
  for (const Eigen::Vector3d& local : {Eigen::Vector3d(0.007, 0, 0), Eigen::Vector3d(0, 0.007, 0)}) {
    const scene::Problem actual = shifted(s.scene.problem, s.scene.object, local);
    const Outcome open = run(s.scene.problem, actual, s.plan, s.scene.object, false);
    const Outcome closed = run(s.scene.problem, actual, s.plan, s.scene.object, true);
    open_loop_worst = std::max(open_loop_worst, (open.end - reference.end).head<2>().norm());
    ASSERT_EQ(closed.corrections.size(), 2u);
    EXPECT_TRUE(closed.corrections[0].applied) << closed.corrections[0].refused;
    EXPECT_NEAR(closed.corrections[0].shift, 0.007, 1e-3);
    EXPECT_TRUE(closed.corrections[1].applied) << closed.corrections[1].refused;
    EXPECT_TRUE(closed.success);
    EXPECT_LT((closed.end - reference.end).head<2>().norm(), 0.002) << "local shift " << local.transpose();
  }
  EXPECT_GT(open_loop_worst, 0.004) << "open loop, some shift should have reached the goal";
}

TEST(ExecutionMonitor, AnObjectTooFarOffKeepsTheOpenLoopMotion) {
  const Scripted s = scripted(1);
  const scene::Problem actual = shifted(s.scene.problem, s.scene.object, Eigen::Vector3d(0.03, 0, 0));
  const Outcome o = run(s.scene.problem, actual, s.plan, s.scene.object, true);
  ASSERT_FALSE(o.corrections.empty());
  EXPECT_FALSE(o.corrections[0].applied);
  EXPECT_EQ(o.corrections[0].refused, "too far off");
}

}  // namespace
}  // namespace htamp::sim
