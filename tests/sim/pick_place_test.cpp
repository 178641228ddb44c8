// The scripted pick-and-place in physics: it succeeds with friction grasps (and with welds), the object
// travels with the gripper, and purpose-made failures are caught by the verdict: the object dropped
// mid-transfer, a bystander knocked off the table.
#include <gtest/gtest.h>

#include "geometry/ik.h"
#include "plan/path_timing.h"
#include "script/pick_place.h"
#include "sim/plan_runner.h"
#include "plan/problem_hash.h"
#include "script/rrt_free_motion.h"
#include "../yumi_model.h"

namespace htamp::sim {
namespace {

using htamp::testing::yumi;

// The script as the CLI runs it: free motions by RRT-Connect.
script::PickPlaceScript script_for(const script::PickPlaceScene& s, uint64_t seed) {
  script::PickPlaceOptions o;
  o.seed = seed;
  script::RrtFreeMotion motion(s.problem, yumi(), seed);
  o.motion_planner = &motion;
  script::PickPlaceScript script = script::script_pick_place(s.problem, s.object, s.goal_region, s.arm, yumi(), o);
  EXPECT_TRUE(script.ok) << script.message;
  return script;
}

// Records, while the plan's steps carry the object, how far the object's offset from the TCP drifts.
struct FollowProbe : ExecutionObserver {
  const plan::PlanStep* steps = nullptr;
  int tcp_site = -1, body = -1;
  bool have_reference = false;
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  double worst = 0, travelled = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();

  void on_physics_step(const mjModel*, mjData* d, int step) override {
    // Steps 4..6: lift, transfer, descend (the object in the closed hand).
    if (step < 4 || step > 6) return;
    const Eigen::Vector3d tcp(d->site_xpos + 3 * tcp_site), obj(d->xpos + 3 * body);
    if (!have_reference) {
      reference = obj - tcp;
      first = obj;
      have_reference = true;
    }
    worst = std::max(worst, ((obj - tcp) - reference).norm());
    travelled = std::max(travelled, (obj - first).norm());
  }
};

TEST(PickPlace, FrictionGraspSucceedsAndObjectFollowsTheTcp) {
  const script::PickPlaceScene s = script::make_pick_place_scene(1);
  const script::PickPlaceScript script = script_for(s, 1);
  ASSERT_EQ(script.plan.steps.size(), 10u);
  PlanRunner runner(s.problem, RunOptions{});
  FollowProbe probe;
  probe.tcp_site = mj_name2id(runner.model(), mjOBJ_SITE, "tcp_r");
  probe.body = mj_name2id(runner.model(), mjOBJ_BODY, "a");
  const Verdict v = runner.run(script.plan, "pick-place", &probe);
  EXPECT_TRUE(v.success()) << verdict_to_json(v);
  EXPECT_GT(probe.travelled, 0.1) << "the object should travel with the gripper";
  EXPECT_LT(probe.worst, 0.005) << "the object slipped in the fingers";
}

TEST(PickPlace, WeldGraspSucceeds) {
  const script::PickPlaceScene s = script::make_pick_place_scene(2);
  RunOptions ro;
  ro.execution.weld_grasps = true;
  PlanRunner runner(s.problem, ro);
  const Verdict v = runner.run(script_for(s, 2).plan, "pick-place");
  EXPECT_TRUE(v.success()) << verdict_to_json(v);
}

TEST(PickPlace, OpeningTheGripperMidTransferIsADrop) {
  const script::PickPlaceScene s = script::make_pick_place_scene(3);
  script::PickPlaceScript script = script_for(s, 3);
  // After the lift (step 4), open the hand: the object falls back to the table instead of reaching the goal.
  plan::PlanStep open;
  open.kind = plan::StepKind::Gripper;
  open.arm = plan::PlanArm::Right;
  open.command = plan::GripperCommand::Open;
  open.duration = 0.4;
  open.object = "a";
  script.plan.steps.insert(script.plan.steps.begin() + 5, open);
  PlanRunner runner(s.problem, RunOptions{});
  const Verdict v = runner.run(script.plan, "dropping plan");
  EXPECT_FALSE(v.goal_met) << verdict_to_json(v);
  EXPECT_FALSE(v.success());
  ASSERT_EQ(v.literals.size(), 1u);
  EXPECT_FALSE(v.literals[0].holds);
  EXPECT_FALSE(v.literals[0].reason.empty());
}

TEST(PickPlace, SweepingABystanderOffTheTableIsCollateralDamage) {
  script::PickPlaceScene s = script::make_pick_place_scene(4);
  scene::MovableObject& b = *s.problem.find_movable("b");
  // The bystander stands near the right edge of the table (y = -0.5); the right hand sweeps through it fast.
  b.pose.translation().x() = 0.40;
  b.pose.translation().y() = -0.47;
  s.problem.find_movable("a")->pose.translation().head<2>() = Eigen::Vector2d(0.45, 0.1);  // out of the way
  const double top = s.problem.table.top_z;
  const geometry::IkSolver ik(yumi(), geometry::Arm::Right);
  std::vector<std::vector<double>> rows;
  std::optional<geometry::ArmConfig> prev;
  for (int i = 0; i <= 20; ++i) {
    geometry::Pose target = geometry::Pose::Identity();
    target.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // pointing down
    target.translation() = Eigen::Vector3d(0.40, -0.30 - 0.17 * i / 20.0, top + 0.04);
    geometry::IkRequest req;
    req.target = target;
    req.preferred = prev;
    req.seed = i;
    const geometry::IkResult r = ik.solve(req);
    ASSERT_TRUE(r.ok()) << "sweep waypoint " << i << " unreachable";
    prev = r.solutions.front();
    rows.emplace_back(prev->data(), prev->data() + 7);
  }
  plan::HybridPlan plan;
  plan.problem = {s.problem.name, plan::problem_hash(s.problem)};
  plan.initial.arm[1] = rows.front();
  plan::PathTimingLimits fast;
  fast.max_joint_speed = 3.0;
  plan::PlanStep sweep = plan::timed_trajectory(plan::PlanArm::Right, rows, fast);
  sweep.action = "(sweep right)";
  plan.steps.push_back(sweep);
  PlanRunner runner(s.problem, RunOptions{});
  const Verdict v = runner.run(plan, "sweeping plan");
  EXPECT_FALSE(v.success());
  bool fell = false;
  for (const ObjectOutcome& o : v.objects)
    if (o.name == "b") fell = o.fell_off;
  EXPECT_TRUE(fell) << verdict_to_json(v);
  ASSERT_EQ(v.damage.size(), 1u) << verdict_to_json(v);
  EXPECT_EQ(v.damage.front(), "b fell off the table");
}

}  // namespace
}  // namespace htamp::sim
