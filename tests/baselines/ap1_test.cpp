#include <gtest/gtest.h>

#include <algorithm>

#include "baselines/ap1_refine.h"
#include "clutter_problem.h"
#include "geometry/model_paths.h"
#include "plan/plan_json.h"

namespace htamp::baselines {
namespace {

geometry::RobotModel robot() { return geometry::RobotModel::from_urdf_file(geometry::default_urdf_path()); }

// Clutter-10 scene 1: the optimistic first plan picks the target straight away; its neighbours are in the
// way, so refinement fails, the interface layer names them (isCrit) and FF re-plans around them. (Ap1 needs
// about a minute on clutter-15 scene 1 on this machine kind: too slow for the fast suite.)
TEST(Ap1, ReplansAfterARefinementFailureAndRecordsTheObstruction) {
  const scene::Problem problem = clutter(10, 1);
  Ap1Options o;
  o.seed = 1;
  o.timeout = 0;  // bounded by restarts and re-plans, not seconds: the same answer however slow the machine
  const Ap1Result r = solve_ap1(problem, robot(), o);
  ASSERT_EQ(r.status, PlannerOutcome::Status::Solved) << r.message;
  EXPECT_GT(r.replans, 0);
  EXPECT_GE(r.task_plans, r.replans + 1);
  ASSERT_FALSE(r.obstructions.empty());
  EXPECT_EQ(static_cast<long>(r.obstructions.size()), r.learned_facts);
  EXPECT_TRUE(std::any_of(r.obstructions.begin(), r.obstructions.end(),
                          [](const std::string& f) { return f.rfind("(iscrit ", 0) == 0; }));
  // The plan moves objects out of the way before the target: more than one object is picked.
  int picks = 0;
  for (const std::string& a : r.plan) picks += a.rfind("(pickup ", 0) == 0 || a.rfind("(unstack ", 0) == 0;
  EXPECT_GT(picks, 1);
  EXPECT_GT(r.motion_queries, 0);
  EXPECT_FALSE(r.hybrid.steps.empty());
}

TEST(Ap1, SameSeedSamePlan) {
  const scene::Problem problem = clutter(10, 1);
  const geometry::RobotModel model = robot();
  Ap1Options o;
  o.seed = 2;
  o.timeout = 0;  // bounded by restarts and re-plans, not seconds: the same plans however slow the build
  const Ap1Result a = solve_ap1(problem, model, o);
  const Ap1Result b = solve_ap1(problem, model, o);
  ASSERT_EQ(a.status, PlannerOutcome::Status::Solved) << a.message;
  ASSERT_EQ(a.status, b.status);
  EXPECT_EQ(a.plan, b.plan);
  EXPECT_EQ(a.obstructions, b.obstructions);
  EXPECT_EQ(plan::plan_to_json(a.hybrid), plan::plan_to_json(b.hybrid));
}

}  // namespace
}  // namespace htamp::baselines
