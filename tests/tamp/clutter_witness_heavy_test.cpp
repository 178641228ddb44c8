// Heavy (ctest -L heavy): the witnesses of the clutter sweep's scenes (experiments/clutter.yaml: N = 15 ..
// 40, scene seeds 1-10) and of scenes it never uses (seeds 11-20), each read back from its JSON form and
// run in MuJoCo: every one holds under the full verdict. Prints per N the resampled variants, removals and
// one-arm removals.
#include <gtest/gtest.h>

#include <cstdio>

#include "../yumi_model.h"
#include "plan/plan_json.h"
#include "sim/plan_runner.h"
#include "harness/witnessed_clutter.h"
#include "tamp/clutter_witness.h"

namespace htamp::tamp {
namespace {

using htamp::testing::yumi;

void expect_witnesses_hold(int n, uint64_t first_seed, uint64_t last_seed) {
  int held = 0, scenes = 0, resampled = 0, removals = 0, one_arm = 0, both = 0;
  for (uint64_t seed = first_seed; seed <= last_seed; ++seed) {
    SCOPED_TRACE("clutter-" + std::to_string(n) + " seed " + std::to_string(seed));
    scene::ClutterParams p;
    p.objects = n;
    p.seed = seed;
    const WitnessedClutter w = generate_witnessed_clutter(p, yumi(), harness::witnessed_clutter_options());
    ++scenes;
    resampled += static_cast<int>(w.variant);
    removals += static_cast<int>(w.witness.removals.size());
    for (const WitnessRemoval& r : w.witness.removals) one_arm += r.one_arm();
    both += w.witness.needs_both_arms();
    const plan::HybridPlan plan = plan::parse_plan_json(plan::plan_to_json(w.witness.plan), "witness.json");
    sim::PlanRunner runner(w.scene.problem, sim::RunOptions{});
    const sim::Verdict v = runner.run(plan, "witness.json");
    for (const std::string& d : v.damage) ADD_FAILURE() << d;
    EXPECT_TRUE(v.success());
    held += v.success();
  }
  std::printf("clutter-%d seeds %llu-%llu: %d/%d witnesses hold in MuJoCo; %d variants resampled, %d removals, "
              "%d of them one-arm, %d scenes with one-arm work for both arms\n",
              n, static_cast<unsigned long long>(first_seed), static_cast<unsigned long long>(last_seed), held, scenes,
              resampled, removals, one_arm, both);
  EXPECT_EQ(held, scenes);
}

class SweepWitnesses : public ::testing::TestWithParam<int> {};

TEST_P(SweepWitnesses, HoldInPhysicsForTheSweepsSeeds) { expect_witnesses_hold(GetParam(), 1, 10); }
TEST_P(SweepWitnesses, HoldInPhysicsForUnseenSeeds) { expect_witnesses_hold(GetParam(), 11, 20); }

INSTANTIATE_TEST_SUITE_P(ClutterWitnessHeavy, SweepWitnesses, ::testing::Values(15, 20, 25, 30, 35, 40));

}  // namespace
}  // namespace htamp::tamp
