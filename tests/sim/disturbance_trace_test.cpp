// The execution trace (RunOptions::trace, `htamp execute --trace`) names what holds an arm back: a
// forearm driven onto the table is reported touching the table's geom, and the step's tracking error
// names the joint that lags. A plan that stays clear of the table reports neither.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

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

// The right arm from its start to `to` in one timed trajectory; the trace's text.
std::string traced_run(const geometry::ArmConfig& to) {
  const scene::Problem p = clear_table();
  plan::HybridPlan plan;
  plan.problem = {p.name, plan::problem_hash(p)};
  geometry::ArmConfig from;
  for (int j = 0; j < geometry::kArmDof; ++j) from[j] = p.start.right[j];
  plan.steps.push_back(plan::timed_path(geometry::Arm::Right, {from, to}));
  plan.steps.back().action = "(move rarm)";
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

}  // namespace
}  // namespace htamp::sim
