// The executor on a small two-arm toy model: trajectories are tracked, the idle arm holds, grippers move,
// a weld grasp carries the box, and plans that do not fit the model are refused with a clear message.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "sim/executor.h"
#include "sim/model_loader.h"
#include "plan/plan_json.h"

namespace htamp::sim {
namespace {

const std::string kToyPath = std::string(HTAMP_SOURCE_DIR) + "/tests/sim/data/toy_arms.xml";

RobotBinding toy_binding() {
  RobotBinding b;
  const char* side[2] = {"left", "right"};
  const char* s[2] = {"l", "r"};
  for (int a = 0; a < 2; ++a) {
    ArmBinding& arm = b.arm[a];
    for (int j = 1; j <= 3; ++j) arm.joints.push_back(s[a] + std::to_string(j));
    arm.finger_joints = {std::string(s[a]) + "f1", std::string(s[a]) + "f2"};
    arm.finger_bodies = {std::string(side[a]) + "_finger_a", std::string(side[a]) + "_finger_b"};
    arm.hand_body = std::string(side[a]) + "_hand";
    arm.tcp_site = std::string("tcp_") + side[a];
  }
  return b;
}

struct Toy {
  ModelPtr model = compile_mjcf({"toy_arms.xml", read_text_file(kToyPath)});
  DataPtr data = make_data(model.get());
};

plan::PlanStep trajectory(plan::PlanArm arm, std::vector<double> times, std::vector<std::vector<double>> rows) {
  plan::PlanStep s;
  s.kind = plan::StepKind::Trajectory;
  s.arm = arm;
  s.times = std::move(times);
  s.positions = std::move(rows);
  return s;
}

TEST(Executor, TracksTrajectoryAndIdleArmHolds) {
  Toy toy;
  plan::HybridPlan plan;
  plan.initial.arm[0] = {0.0, 0.0, 0.0};
  plan.initial.arm[1] = {0.2, -0.1, 0.0};
  plan.steps.push_back(trajectory(plan::PlanArm::Left, {0.0, 1.0, 2.0}, {{0, 0, 0}, {0.5, -0.3, 0.2}, {1.0, -0.6, 0.4}}));
  Executor ex(toy.model.get(), toy.data.get(), toy_binding());
  ExecutionOptions opt;
  opt.settle_time = 0.5;
  ExecutionResult r = ex.run(plan, opt);
  EXPECT_FALSE(r.diverged);
  const ResolvedRobot& robot = ex.robot();
  const double want_left[3] = {1.0, -0.6, 0.4};
  const double want_right[3] = {0.2, -0.1, 0.0};
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(toy.data->qpos[robot.arm[0].qpos[j]], want_left[j], 0.01) << "left joint " << j;
    EXPECT_NEAR(toy.data->qpos[robot.arm[1].qpos[j]], want_right[j], 0.01) << "right joint " << j;
  }
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_NEAR(r.steps[0].end_time - r.steps[0].start_time, 2.0, 0.003);
  EXPECT_NEAR(r.sim_time, 2.5, 0.005);
}

TEST(Executor, TrackingErrorStaysSmallMidMotion) {
  Toy toy;
  plan::HybridPlan plan;
  plan.steps.push_back(trajectory(plan::PlanArm::Both, {0.0, 1.0}, {{0, 0, 0, 0, 0, 0}, {0.8, -0.5, 0.3, -0.8, -0.5, 0.3}}));
  struct Probe : ExecutionObserver {
    const ResolvedRobot* robot = nullptr;
    double worst = 0;
    void on_physics_step(const mjModel*, mjData* d, int step) override {
      if (step != 0) return;
      double s = std::min(1.0, d->time / 1.0);
      worst = std::max(worst, std::abs(d->qpos[robot->arm[0].qpos[0]] - 0.8 * s));
      worst = std::max(worst, std::abs(d->qpos[robot->arm[1].qpos[1]] + 0.5 * s));
    }
  } probe;
  Executor ex(toy.model.get(), toy.data.get(), toy_binding());
  probe.robot = &ex.robot();
  ExecutionOptions opt;
  opt.observer = &probe;
  ex.run(plan, opt);
  EXPECT_LT(probe.worst, 0.02);
}

TEST(Executor, GripperOpensAndCloses) {
  Toy toy;
  plan::HybridPlan plan;
  plan.initial.gripper[0] = 0.0;
  plan::PlanStep open;
  open.kind = plan::StepKind::Gripper;
  open.arm = plan::PlanArm::Left;
  open.command = plan::GripperCommand::Open;
  open.opening = 0.02;
  open.duration = 0.6;
  plan.steps.push_back(open);
  Executor ex(toy.model.get(), toy.data.get(), toy_binding());
  ex.run(plan, ExecutionOptions{});
  EXPECT_NEAR(toy.data->qpos[ex.robot().arm[0].finger_qpos[0]], 0.02, 0.002);
  EXPECT_NEAR(toy.data->qpos[ex.robot().arm[0].finger_qpos[1]], 0.02, 0.002);
}

TEST(Executor, WeldGraspCarriesTheBoxWithoutAJump) {
  Toy toy;
  // Put the left hand above the box, weld, lift.
  plan::HybridPlan plan;
  plan.initial.arm[0] = {-0.588, 0.0, 0.0};
  plan::PlanStep close;
  close.kind = plan::StepKind::Gripper;
  close.arm = plan::PlanArm::Left;
  close.command = plan::GripperCommand::Close;
  close.object = "box";
  close.duration = 0.2;
  plan.steps.push_back(close);
  plan.steps.push_back(trajectory(plan::PlanArm::Left, {0.0, 1.0}, {{-0.588, 0.0, 0.0}, {-0.588, -0.5, 0.0}}));
  plan.steps.back().object = "box";
  Executor ex(toy.model.get(), toy.data.get(), toy_binding());
  const int box = mj_name2id(toy.model.get(), mjOBJ_BODY, "box");
  ExecutionOptions opt;
  opt.weld_grasps = true;
  opt.settle_time = 0.2;
  ExecutionResult r = ex.run(plan, opt);
  EXPECT_TRUE(r.manipulated.count("box"));
  // Lifted with the hand: well above its resting height of 0.03.
  EXPECT_GT(toy.data->xpos[3 * box + 2], 0.1);
}

TEST(Executor, RefusesPlansThatDoNotFitTheModel) {
  Toy toy;
  RobotBinding b = toy_binding();
  plan::HybridPlan plan;
  plan.steps.push_back(trajectory(plan::PlanArm::Left, {0.0}, {{0, 0}}));
  try {
    check_plan_against_model(plan, toy.model.get(), b, "p.json");
    FAIL() << "accepted a row of the wrong width";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("steps[0].positions"), std::string::npos) << e.what();
  }
  plan.steps[0] = trajectory(plan::PlanArm::Left, {0.0}, {{0, 0, 0}});
  plan.steps[0].object = "no_such_thing";
  try {
    check_plan_against_model(plan, toy.model.get(), b, "p.json");
    FAIL() << "accepted an unknown object";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown object 'no_such_thing'"), std::string::npos) << e.what();
  }
  plan.steps[0].object.clear();
  plan.joints[0] = {"l1", "l2", "elbow"};
  try {
    check_plan_against_model(plan, toy.model.get(), b, "p.json");
    FAIL() << "accepted an unknown joint";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown joint 'elbow'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace htamp::sim
