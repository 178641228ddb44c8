// Witnessed clutter scenes: every benchmark scene comes with a hybrid plan that solves it, and that plan,
// read back from its JSON form, holds in MuJoCo under the full verdict (the red target held, nothing else
// fell, tipped or moved more than 2 cm without being manipulated). One clutter-15 and one clutter-25 scene
// here; the sweep's scenes (N = 15 .. 40) in clutter_witness_heavy_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>

#include "../yumi_model.h"
#include "scene/problem_yaml.h"
#include "plan/plan_json.h"
#include "sim/plan_runner.h"
#include "harness/witnessed_clutter.h"
#include "tamp/clutter_witness.h"

namespace htamp::tamp {
namespace {

using htamp::testing::yumi;

WitnessedClutter witnessed(int n, uint64_t seed) {
  scene::ClutterParams p;
  p.objects = n;
  p.seed = seed;
  return generate_witnessed_clutter(p, yumi(), harness::witnessed_clutter_options());
}

// The witness as a file would carry it, executed on the scene as a file would carry it.
sim::Verdict run_from_files(const WitnessedClutter& w) {
  const scene::Problem problem = scene::load_problem_string(scene::write_problem_yaml(w.scene.problem), "c.yaml");
  const plan::HybridPlan plan = plan::parse_plan_json(plan::plan_to_json(w.witness.plan), "witness.json");
  sim::PlanRunner runner(problem, sim::RunOptions{});
  return runner.run(plan, "witness.json");
}

void expect_witness_holds(int n, uint64_t seed) {
  SCOPED_TRACE("clutter-" + std::to_string(n) + " seed " + std::to_string(seed));
  const WitnessedClutter w = witnessed(n, seed);
  ASSERT_TRUE(w.witness.ok) << w.witness.failure;
  EXPECT_EQ(w.rejected.size(), w.variant) << "every earlier variant was rejected, with its reason";
  // Blockers go (the ring among them), then an arm picks the target.
  EXPECT_FALSE(w.witness.removals.empty());
  ASSERT_FALSE(w.witness.actions.empty());
  EXPECT_EQ(w.witness.actions.back().rfind("(pickup ", 0), 0u) << w.witness.actions.back();
  int ring_removed = 0;
  for (const WitnessRemoval& r : w.witness.removals)
    ring_removed += std::count(w.scene.ring.begin(), w.scene.ring.end(), r.object) > 0;
  EXPECT_GE(ring_removed, 1) << "the target's ring is opened";
  const sim::Verdict v = run_from_files(w);
  EXPECT_TRUE(v.goal_met);
  EXPECT_FALSE(v.diverged);
  for (const std::string& d : v.damage) ADD_FAILURE() << d;
  EXPECT_TRUE(v.success());
}

TEST(ClutterWitness, FifteenObjectsWitnessHoldsInPhysics) { expect_witness_holds(15, 2); }

TEST(ClutterWitness, TwentyFiveObjectsWitnessHoldsInPhysics) { expect_witness_holds(25, 3); }

TEST(ClutterWitness, SameSeedSameSceneAndWitness) {
  const WitnessedClutter a = witnessed(15, 4), b = witnessed(15, 4);
  EXPECT_EQ(scene::write_problem_yaml(a.scene.problem), scene::write_problem_yaml(b.scene.problem));
  EXPECT_EQ(plan::plan_to_json(a.witness.plan), plan::plan_to_json(b.witness.plan));
}

// The searches are tried in order, each over every variant: a later search only where the earlier found
// nothing. The one with closer places differs from the default by its keep-out alone, the tight one by
// its gap and samples.
TEST(ClutterWitness, ALaterSearchOnlyWhereTheEarlierFoundNone) {
  const WitnessOptions base, closer = closer_places(base);
  EXPECT_DOUBLE_EQ(closer.keep_out_radius, 0.5 * base.keep_out_radius);
  EXPECT_DOUBLE_EQ(closer.keep_out_corridor, 0.5 * base.keep_out_corridor);
  EXPECT_DOUBLE_EQ(closer.place_gap, base.place_gap);
  EXPECT_EQ(closer.place_attempts, base.place_attempts);
  const WitnessOptions tight = tight_places(base);
  EXPECT_LT(tight.place_gap, base.place_gap);
  EXPECT_GT(tight.place_gap, 0.0);
  EXPECT_EQ(tight.place_samples, 2 * base.place_samples);
  EXPECT_DOUBLE_EQ(tight.keep_out_radius, base.keep_out_radius);
  const WitnessedClutter first = witnessed(15, 4);
  EXPECT_EQ(first.search, 0);
  scene::ClutterParams p;
  p.objects = 15;
  p.seed = 4;
  WitnessedClutterOptions o = harness::witnessed_clutter_options();
  WitnessOptions none = base;
  none.place_attempts = 0;  // no place for any blocker: no witness in any scene with a ring
  const int variants = static_cast<int>(first.variant) + 1;
  o.searches = {{none, 0, variants}, {base, 0, variants}};
  const WitnessedClutter w = generate_witnessed_clutter(p, yumi(), o);
  EXPECT_EQ(w.search, 1);
  EXPECT_EQ(w.variant, first.variant);
  EXPECT_EQ(w.rejected.size(), first.rejected.size() + variants);
  EXPECT_EQ(scene::write_problem_yaml(w.scene.problem), scene::write_problem_yaml(first.scene.problem));
  EXPECT_EQ(plan::plan_to_json(w.witness.plan), plan::plan_to_json(first.witness.plan));
}

// A scene whose only witness the judge refuses is replaced by the seed's next variant; the reasons are kept.
TEST(ClutterWitness, RefusedWitnessMovesOnToTheNextVariant) {
  scene::ClutterParams p;
  p.objects = 15;
  p.seed = 5;
  WitnessedClutterOptions o;
  int calls = 0;
  o.judge = [&calls](const scene::Problem&, const plan::HybridPlan&) { return ++calls == 1 ? "refused" : ""; };
  const WitnessedClutter w = generate_witnessed_clutter(p, yumi(), o);
  EXPECT_GE(w.variant, 1u);
  ASSERT_FALSE(w.rejected.empty());
  EXPECT_NE(w.rejected.back().find("refused"), std::string::npos);
  EXPECT_NE(w.scene.problem.name.find("_v"), std::string::npos) << w.scene.problem.name;
  o.searches = {{WitnessOptions{}, 0, 1}};
  o.judge = [](const scene::Problem&, const plan::HybridPlan&) { return std::string("refused"); };
  EXPECT_THROW(generate_witnessed_clutter(p, yumi(), o), InputError);
}

// A later search may go over scenes the earlier ones did not reach: it starts at its first variant.
TEST(ClutterWitness, ASearchStartsAtItsFirstVariant) {
  scene::ClutterParams p;
  p.objects = 15;
  p.seed = 5;
  WitnessedClutterOptions o;
  o.searches = {{WitnessOptions{}, 3, 24}};
  const WitnessedClutter w = generate_witnessed_clutter(p, yumi(), o);
  EXPECT_GE(w.variant, 3u);
  EXPECT_EQ(w.rejected.size(), w.variant - 3);
  if (!w.rejected.empty()) {
    EXPECT_EQ(w.rejected.front().rfind("variant 3:", 0), 0u) << w.rejected.front();
  }
}

}  // namespace
}  // namespace htamp::tamp
