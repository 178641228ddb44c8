// The YuMi gripper in physics: one servo moves both fingers (the second finger is coupled to the first, as
// the URDF's mimic joint says), so closing on a part that stands off-centre between the jaws pushes it to
// the middle, as the real Smart Gripper does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene/grasps.h"
#include "script/pick_place.h"
#include "sim/plan_runner.h"
#include "plan/problem_hash.h"
#include "../yumi_model.h"

namespace htamp::sim {
namespace {

using htamp::testing::yumi;

// The part's offset from the TCP along the closing direction (TCP x), at the end of chosen plan steps.
struct OffsetProbe : ExecutionObserver {
  int tcp_site = -1, body = -1;
  std::vector<double> offset_after_step;  // m, per step
  std::vector<double> finger_gap_error;   // |finger 1 - finger 2| (m), per step
  std::vector<int> finger_qpos;
  void on_step_end(const mjModel*, mjData* d, int, const std::string&) override {
    const double* x = d->site_xmat + 9 * tcp_site;  // row-major: column 0 = x[0], x[3], x[6]
    double along = 0;
    for (int k = 0; k < 3; ++k) along += (d->xpos[3 * body + k] - d->site_xpos[3 * tcp_site + k]) * x[3 * k];
    offset_after_step.push_back(along);
    finger_gap_error.push_back(std::abs(d->qpos[finger_qpos[0]] - d->qpos[finger_qpos[1]]));
  }
};

TEST(Gripper, ClosingCentresAnOffCentreBox) {
  script::PickPlaceScene s = script::make_pick_place_scene(1);
  script::PickPlaceOptions o;
  o.seed = 1;
  const script::PickPlaceScript script = script::script_pick_place(s.problem, s.object, s.goal_region, s.arm, yumi(), o);
  ASSERT_TRUE(script.ok) << script.message;

  // Move the box 3 mm along the closing direction of the grasp the script chose: the open jaws still clear
  // it (4 mm slack per side), but one of them now meets it first.
  scene::MovableObject& box = s.problem.movable.front();
  ASSERT_EQ(box.name, s.object);
  scene::GraspPolicy top;
  top.side = false;
  int found = 0;
  Eigen::Vector3d closing = Eigen::Vector3d::Zero();
  for (const scene::Grasp& g : scene::object_grasps(box, top))
    if (g.name == script.grasp) {
      closing = (box.pose * g.object_T_tcp).linear().col(0);
      ++found;
    }
  ASSERT_EQ(found, 1) << script.grasp;
  const double shift = 0.003;
  box.pose.translation() += shift * closing;

  // The script up to and including the closing of the gripper: open, move above, approach, close.
  plan::HybridPlan plan = script.plan;
  ASSERT_GE(plan.steps.size(), 4u);
  ASSERT_EQ(plan.steps[3].command, plan::GripperCommand::Close);
  plan.steps.resize(4);
  plan.problem.hash = plan::problem_hash(s.problem);

  RunOptions ro;
  ro.execution.settle_time = 0.3;
  PlanRunner runner(s.problem, ro);
  OffsetProbe probe;
  probe.tcp_site = mj_name2id(runner.model(), mjOBJ_SITE, "tcp_r");
  probe.body = mj_name2id(runner.model(), mjOBJ_BODY, s.object.c_str());
  probe.finger_qpos = runner.robot().arm[1].finger_qpos;
  ASSERT_EQ(probe.finger_qpos.size(), 2u);
  runner.run(plan, "gripper-test", &probe);
  ASSERT_EQ(probe.offset_after_step.size(), 5u);  // four steps and the settled state

  // Before closing the box stands off-centre by the shift; closed, it sits between the jaws.
  EXPECT_NEAR(std::abs(probe.offset_after_step[2]), shift, 0.001);
  EXPECT_LT(std::abs(probe.offset_after_step[3]), 0.0007) << "the closed gripper did not centre the box";
  EXPECT_LT(std::abs(probe.offset_after_step[4]), 0.0007);
  // Both fingers moved as one: equal openings, closed on the 35 mm box.
  EXPECT_LT(probe.finger_gap_error[4], 0.0003);
  const mjData* d = runner.data();
  EXPECT_NEAR(d->qpos[probe.finger_qpos[0]] + d->qpos[probe.finger_qpos[1]], box.size.x(), 0.002);
}

}  // namespace
}  // namespace htamp::sim

namespace htamp::sim {
namespace {

// The TCP's and the object's heights (m) at the end of every plan step.
struct HeightProbe : ExecutionObserver {
  int tcp_site = -1, body = -1;
  std::vector<double> tcp_z, object_z;
  void on_step_end(const mjModel*, mjData* d, int, const std::string&) override {
    tcp_z.push_back(d->site_xpos[3 * tcp_site + 2]);
    object_z.push_back(d->xpos[3 * body + 2]);
  }
};

HeightProbe run_with_release_search(double search) {
  const script::PickPlaceScene s = script::make_pick_place_scene(1);
  script::PickPlaceOptions o;
  o.seed = 1;
  o.place_clearance = 0.008;  // planned to let go 8 mm above the table
  const script::PickPlaceScript script = script::script_pick_place(s.problem, s.object, s.goal_region, s.arm, yumi(), o);
  EXPECT_TRUE(script.ok) << script.message;
  RunOptions ro;
  ro.execution.release_search = search;
  PlanRunner runner(s.problem, ro);
  HeightProbe probe;
  probe.tcp_site = mj_name2id(runner.model(), mjOBJ_SITE, "tcp_r");
  probe.body = mj_name2id(runner.model(), mjOBJ_BODY, s.object.c_str());
  runner.run(script.plan, "release-test", &probe);
  return probe;
}

// Step 6 ends the descent with the box held above the table; step 7 opens the fingers (the release).
TEST(Gripper, ReleaseLowersThePartUntilItRests) {
  const double top = scene::Table{}.top_z, half_height = 0.035;
  const HeightProbe searched = run_with_release_search(0.01);
  const HeightProbe planned = run_with_release_search(0.0);
  ASSERT_EQ(searched.tcp_z.size(), 11u);
  ASSERT_EQ(planned.tcp_z.size(), 11u);
  EXPECT_GT(searched.object_z[6] - half_height - top, 0.005) << "the box should hang above the table";
  // With the search the hand comes down before letting go; without it, it opens where the plan says.
  EXPECT_GT(searched.tcp_z[6] - searched.tcp_z[7], 0.004);
  EXPECT_LT(std::abs(planned.tcp_z[6] - planned.tcp_z[7]), 0.001);
  EXPECT_NEAR(searched.object_z[7] - half_height, top, 0.001);
}

}  // namespace
}  // namespace htamp::sim

namespace htamp::sim {
namespace {

// The held part's tilt from upright (deg) at the end of every plan step.
struct TiltProbe : ExecutionObserver {
  int body = -1;
  std::vector<double> tilt_deg;
  void on_step_end(const mjModel*, mjData* d, int, const std::string&) override {
    const double cz = std::clamp(d->xmat[9 * body + 8], -1.0, 1.0);  // z axis's world z
    tilt_deg.push_back(std::acos(cz) * 180.0 / M_PI);
  }
};

double tilt_after_holding(const script::PickPlaceScene& s, const plan::HybridPlan& lifted, double wait,
                          int noslip_iterations) {
  plan::HybridPlan plan = lifted;
  plan::PlanStep hold;
  hold.kind = plan::StepKind::Wait;
  hold.duration = wait;
  plan.steps.push_back(hold);
  RunOptions ro;
  ro.scene.noslip_iterations = noslip_iterations;
  PlanRunner runner(s.problem, ro);
  TiltProbe probe;
  probe.body = mj_name2id(runner.model(), mjOBJ_BODY, s.object.c_str());
  runner.run(plan, "hold-test", &probe);
  return probe.tilt_deg.back();
}

// A heavy box lifted in a grasp 11 mm off its centre of mass (as a shifted top grasp holds it) and held
// still for 40 s, as an arm waits while the other works: gravity's steady torque about the fingers' axis
// must not turn it in the grasp. MuJoCo's soft contacts alone let it creep.
TEST(Gripper, AnOffCentreGraspHoldsAHeavyBoxWhileTheArmWaits) {
  script::PickPlaceScene s = script::make_pick_place_scene(1);
  scene::MovableObject& box = s.problem.movable.front();
  ASSERT_EQ(box.name, s.object);
  box.size = Eigen::Vector3d(0.044, 0.044, 0.08);  // the tray/shelf scene's A
  box.mass = 0.15;
  box.pose.translation().z() = s.problem.table.top_z + 0.5 * box.size.z();
  script::PickPlaceOptions o;
  o.seed = 1;
  const script::PickPlaceScript script = script::script_pick_place(s.problem, s.object, s.goal_region, s.arm, yumi(), o);
  ASSERT_TRUE(script.ok) << script.message;
  // Shift the box across the fingers' plane (TCP y), so the jaws close 11 mm from its centre.
  scene::GraspPolicy top;
  top.side = false;
  Eigen::Vector3d across = Eigen::Vector3d::Zero();
  for (const scene::Grasp& g : scene::object_grasps(box, top))
    if (g.name == script.grasp) across = (box.pose * g.object_T_tcp).linear().col(1);
  ASSERT_GT(across.norm(), 0.5) << script.grasp;
  box.pose.translation() += 0.011 * across;
  // Open, above, approach, close, lift.
  plan::HybridPlan lifted = script.plan;
  ASSERT_GE(lifted.steps.size(), 5u);
  ASSERT_EQ(lifted.steps[3].command, plan::GripperCommand::Close);
  lifted.steps.resize(5);
  lifted.problem.hash = plan::problem_hash(s.problem);

  EXPECT_LT(tilt_after_holding(s, lifted, 40.0, SceneBuildOptions{}.noslip_iterations), 1.0);
  // Without the noslip solver the same hold creeps (7 deg measured): the test tells the two apart.
  EXPECT_GT(tilt_after_holding(s, lifted, 40.0, 0), 3.0);
}

}  // namespace
}  // namespace htamp::sim
