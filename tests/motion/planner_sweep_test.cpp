// Heavy: many seeded table queries per arm, every returned path re-validated at 4x the resolution.
#include "motion_fixture.h"

namespace htamp::motion::testing {
namespace {

class PlannerSweep : public MotionTest {};

TEST_F(PlannerSweep, FortyQueriesPerArm) {
  int solved = 0, run = 0;
  for (Arm arm : {Arm::Left, Arm::Right})
    for (uint64_t seed = 100; seed < 140; ++seed) {
      CollisionWorld w = make_world();
      MotionQuery q;
      if (!table_query(w, arm, seed, 20 + static_cast<int>(seed % 21), q)) continue;
      ++run;
      const MotionPlan plan = ArmMotionPlanner(w).plan(q);
      if (!plan.ok()) continue;
      ++solved;
      expect_valid_finely(w, q, plan.path);
    }
  EXPECT_GE(run, 60);
  EXPECT_GE(solved, run - 2);  // a query or two may be genuinely hard within the iteration budget
}

}  // namespace
}  // namespace htamp::motion::testing
