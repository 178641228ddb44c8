#include <gtest/gtest.h>

#include "baselines/ap2_kpiece.h"
#include "clutter_problem.h"
#include "../yumi_model.h"
#include "scene/problem_yaml.h"
#include "plan/plan_json.h"
#include "sim/plan_runner.h"
#include "plan/problem_hash.h"

#include <cmath>

namespace htamp::baselines {
namespace {

TEST(Ap2, SameSeedSamePlan) {
  const scene::Problem problem = clutter(15, 1);
  Ap2Options o;
  o.seed = 7;
  o.max_propagations = 150;
  const Ap2Result a = solve_ap2(problem, testing::yumi(), o);
  const Ap2Result b = solve_ap2(problem, testing::yumi(), o);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.propagations, b.propagations);
  EXPECT_EQ(a.tree_motions, b.tree_motions);
  EXPECT_EQ(a.best_goal_distance, b.best_goal_distance);
  EXPECT_EQ(plan::plan_to_json(a.hybrid), plan::plan_to_json(b.hybrid));
  EXPECT_GT(a.tree_motions, 10);
  // Another seed grows another tree.
  o.seed = 8;
  const Ap2Result c = solve_ap2(problem, testing::yumi(), o);
  EXPECT_NE(a.best_goal_distance, c.best_goal_distance);
}

TEST(Ap2, BudgetCountsPropagationsNotSeconds) {
  const scene::Problem problem = clutter(15, 2);
  Ap2Options o;
  o.max_propagations = 80;
  const Ap2Result r = solve_ap2(problem, testing::yumi(), o);
  EXPECT_GE(r.propagations, 80);
  EXPECT_LE(r.propagations, 80 + o.max_control_steps);
  EXPECT_NE(r.status, Ap2Result::Status::Timeout);
}

// With nothing to push, the steering (joint space to a pre-grasp the arm reaches, then along the approach)
// brings the hand to a grasp and the plan holds when replayed in a fresh simulation.
TEST(Ap2, GraspsAFreeStandingTargetAndThePlanHoldsInPhysics) {
  scene::Problem problem = clutter(15, 1);
  std::string why;
  const std::string target = grasp_target(problem, why);
  ASSERT_FALSE(target.empty()) << why;
  problem.movable = {*problem.find_movable(target)};
  Ap2Options o;
  o.max_propagations = 3000;
  const Ap2Result r = solve_ap2(problem, testing::yumi(), o);
  ASSERT_EQ(r.status, Ap2Result::Status::Solved) << r.message << " (closest " << r.best_goal_distance << " m)";
  EXPECT_GT(r.reachable_grasps, 0);
  EXPECT_EQ(r.least_in_the_way, 0);
  EXPECT_GE(r.grasp_tests, 1);
  sim::RunOptions ro;
  ro.thresholds = ap2_thresholds();
  sim::PlanRunner runner(problem, ro);
  const sim::Verdict v = runner.run(r.hybrid, "ap2 replay");
  EXPECT_TRUE(v.success()) << sim::verdict_to_json(v);
}

TEST(Ap2, TrayShelfIsNotApplicable) {
  const scene::Problem problem = scene::load_problem_file(std::string(HTAMP_SOURCE_DIR) + "/domains/tray_shelf/tray_shelf.yaml");
  const Ap2Result r = solve_ap2(problem, testing::yumi(), {});
  EXPECT_EQ(r.status, Ap2Result::Status::NotApplicable);
  EXPECT_FALSE(r.message.empty());
}

// Ap2 may push objects, not push them off the table: a bystander at the table's edge shoved over it (the
// robot holding its posture meanwhile) is damage under Ap2's verdict, which ignores mere displacement.
TEST(Ap2, AnObjectPushedOffTheTableFailsTheVerdict) {
  const scene::Problem problem = clutter(15, 1);
  int edge = 0;  // the object nearest the left table edge (+y)
  for (int i = 0; i < static_cast<int>(problem.movable.size()); ++i)
    if (problem.movable[i].pose.translation().y() > problem.movable[edge].pose.translation().y()) edge = i;
  sim::RunOptions ro;
  ro.thresholds = ap2_thresholds();
  EXPECT_TRUE(std::isinf(ro.thresholds.moved));
  sim::PlanRunner runner(problem, ro);
  struct Shove : sim::ExecutionObserver {
    int body = 0;
    double force = 0;
    long steps = 0;
    void on_physics_step(const mjModel*, mjData* d, int) override {
      d->xfrc_applied[6 * body + 1] = ++steps < 125 ? force : 0.0;  // along +y for 0.5 s
    }
  } shove;
  shove.body = runner.scene().index.movable_body[edge];
  shove.force = 1.5 * problem.movable[edge].mass * 9.81;
  plan::HybridPlan plan;
  plan.problem = {problem.name, plan::problem_hash(problem)};
  plan::PlanStep wait;
  wait.kind = plan::StepKind::Wait;
  wait.duration = 1.0;
  plan.steps.push_back(wait);
  const sim::Verdict v = runner.run(plan, "shove", &shove);
  ASSERT_EQ(v.objects.size(), problem.movable.size());
  EXPECT_TRUE(v.objects[edge].fell_off) << v.objects[edge].name << " ends at " << v.objects[edge].end.transpose();
  EXPECT_FALSE(v.success());
  int naming_edge = 0;
  for (const std::string& line : v.damage) naming_edge += line.find(problem.movable[edge].name + " fell") == 0;
  EXPECT_EQ(naming_edge, 1);
}

}  // namespace
}  // namespace htamp::baselines
