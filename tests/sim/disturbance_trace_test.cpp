// The execution trace (RunOptions::trace, `htamp execute --trace`) names what holds an arm back: a
// forearm driven onto the table is reported touching the table's geom, and the step's tracking error
// names the joint that lags. A plan that stays clear of the table reports neither, and objects resting in
// the tray or on a shelf are not robot touches.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/file.h"
#include "plan/path_timing.h"
#include "plan/problem_hash.h"
#include "scene/problem_yaml.h"
#include "sim/plan_runner.h"

namespace htamp::sim {
namespace {

const std::string kOneBox = std::string(HTAMP_SOURCE_DIR) + "/tests/sim/data/one_box.yaml";

// The one-box scene with its objects at the table's far left corner, out of the right arm's way.
scene::Problem clear_table() {
  scene::Problem p = scene::load_problem_file(kOneBox);
  for (size_t i = 0; i < p.movable.size(); ++i) p.movable[i].pose.translation().head<2>() = Eigen::Vector2d(0.70, 0.40 - 0.08 * i);
  return p;
}

// The trace's text of `steps` run on `p`.
std::string traced_run(const scene::Problem& p, std::vector<plan::PlanStep> steps) {
  plan::HybridPlan plan;
  plan.problem = {p.name, plan::problem_hash(p)};
  plan.steps = std::move(steps);
  std::FILE* trace = std::tmpfile();
  RunOptions ro;
  ro.trace = trace;
  ro.execution.settle_time = 0.2;
  PlanRunner runner(p, ro);
  runner.run(plan, "trace-plan");
  std::string text;
  std::rewind(trace);
  char buf[512];
  while (std::fgets(buf, sizeof buf, trace)) text += buf;
  std::fclose(trace);
  return text;
}

// The right arm from its start to `to` in one timed trajectory on the cleared one-box table.
std::string traced_run(const geometry::ArmConfig& to) {
  const scene::Problem p = clear_table();
  geometry::ArmConfig from;
  for (int j = 0; j < geometry::kArmDof; ++j) from[j] = p.start.right[j];
  plan::PlanStep move = plan::timed_path(geometry::Arm::Right, {from, to});
  move.action = "(move rarm)";
  return traced_run(p, {move});
}

TEST(DisturbanceTrace, NamesTheTableUnderAForearmAndTheLaggingJoint) {
  // A right-arm posture whose forearm housing (yumi_link_5_r) sits 0.1 mm above the table top in the
  // planner's model (a clutter pre-grasp): the joint-space path there drags hand and forearm on the table.
  const geometry::ArmConfig low = (geometry::ArmConfig() << 2.2274, -1.7117, -2.2047, -0.2380, 1.1126, 0.5849, -2.2848)
                                      .finished();
  const std::string text = traced_run(low);
  EXPECT_NE(text.find("yumi_link_5_r touches fixed geom table"), std::string::npos) << text;
  EXPECT_EQ(text.find("touched by"), std::string::npos) << text;  // nothing else in the way
  EXPECT_NE(text.find("max joint tracking error"), std::string::npos) << text;
  EXPECT_NE(text.find("(yumi_joint_"), std::string::npos) << text;
}

TEST(DisturbanceTrace, ReportsNoTableContactForAnArmInTheAir) {
  const scene::Problem p = clear_table();
  geometry::ArmConfig up;
  for (int j = 0; j < geometry::kArmDof; ++j) up[j] = p.start.right[j];
  up[1] += 0.2;  // the shoulder lifts the whole arm
  const std::string text = traced_run(up);
  EXPECT_EQ(text.find("touches fixed geom"), std::string::npos) << text;
  EXPECT_NE(text.find("max joint tracking error"), std::string::npos) << text;
}

// An object resting in the tray touches a fixed body, not the robot: a plan that only waits reports no
// robot touch.
TEST(DisturbanceTrace, ObjectsOnFixedObjectsAreNotTouchedByTheRobot) {
  // The tray/shelf scene with A standing in the tray.
  std::string yaml = read_text_file(std::string(HTAMP_SOURCE_DIR) + "/domains/tray_shelf/tray_shelf.yaml");
  const std::string a_at = "position: [0.523, -0.43], mass: 0.15";
  ASSERT_NE(yaml.find(a_at), std::string::npos);
  yaml.replace(yaml.find(a_at), a_at.size(), "position: [0.50, 0.42], on: tray, mass: 0.15");
  const scene::Problem p = scene::load_problem_string(yaml, "tray_shelf_a_in_tray.yaml");
  plan::PlanStep wait;
  wait.kind = plan::StepKind::Wait;
  wait.duration = 0.5;
  const std::string text = traced_run(p, {wait});
  EXPECT_EQ(text.find("touched by"), std::string::npos) << text;
  EXPECT_EQ(text.find("touches fixed geom"), std::string::npos) << text;
  EXPECT_NE(text.find("max joint tracking error"), std::string::npos) << text;
}

}  // namespace
}  // namespace htamp::sim
