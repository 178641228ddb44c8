// The clutter generator (paper §8): deterministic in (N, seed), valid, built as documented in clutter.h,
// objects sized for the YuMi gripper, and fuller as N grows. Geometry only; the IK proofs are in
// clutter_reach_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "scene/validate.h"

namespace htamp::scene {
namespace {

ClutterScene make(int n, uint64_t seed) {
  ClutterParams params;
  params.objects = n;
  params.seed = seed;
  return generate_clutter(params);
}

double footprint_area(const MovableObject& o) {
  return o.shape == ShapeKind::Box ? o.size.x() * o.size.y() : 3.14159265358979 * o.radius() * o.radius();
}

TEST(Clutter, SameSeedSameSceneOtherSeedOtherScene) {
  EXPECT_EQ(write_problem_yaml(make(20, 7).problem), write_problem_yaml(make(20, 7).problem));
  EXPECT_NE(write_problem_yaml(make(20, 7).problem), write_problem_yaml(make(20, 8).problem));
  EXPECT_NE(write_problem_yaml(make(20, 7).problem), write_problem_yaml(make(25, 7).problem));
}

TEST(Clutter, AcceptanceSweepIsValidAndBuiltAsDocumented) {
  for (int n = 15; n <= 40; n += 5) {
    for (uint64_t seed = 0; seed < 5; ++seed) {
      SCOPED_TRACE("N = " + std::to_string(n) + ", seed " + std::to_string(seed));
      const ClutterScene s = make(n, seed);
      const Problem& p = s.problem;
      ASSERT_EQ(static_cast<int>(p.movable.size()), n + 1);
      EXPECT_EQ(check_clutter_construction(s), "");
      // Side grasps only; the goal is holding the red target with either arm.
      EXPECT_FALSE(p.grasps.top);
      EXPECT_TRUE(p.grasps.side);
      ASSERT_EQ(p.goal.size(), 1u);
      EXPECT_EQ(p.goal[0].to_string(), "(holding ?arm red)");
      EXPECT_GE(s.ring.size(), 6u);
      EXPECT_FALSE(s.corridor_ring.empty());
      EXPECT_GE(s.left_only.size(), 2u);
      EXPECT_GE(s.right_only.size(), 2u);
      int red = 0;
      for (const MovableObject& o : p.movable) {
        // Sized for the YuMi: graspable widths (20..45 mm), heights 60..120 mm, masses 0.05..0.2 kg.
        EXPECT_GE(std::min(o.size.x(), o.size.y()), 0.02) << o.name;
        EXPECT_LE(std::min(o.size.x(), o.size.y()), 0.045) << o.name;
        EXPECT_GE(o.height(), 0.06) << o.name;
        EXPECT_LE(o.height(), 0.12) << o.name;
        EXPECT_GE(o.mass, 0.05) << o.name;
        EXPECT_LE(o.mass, 0.2) << o.name;
        EXPECT_EQ(o.support, "table");
        if (o.color[0] > 0.85f && o.color[1] < 0.1f && o.color[2] < 0.1f) ++red;
      }
      EXPECT_EQ(red, 1) << "exactly one red object";
      // What the generator prints loads back to the same problem.
      const std::string text = write_problem_yaml(p);
      const Problem back = load_problem_string(text, "generated.yaml");
      EXPECT_EQ(write_problem_yaml(back), text);
    }
  }
}

// Harder as N grows: more objects on the same area (more footprint covered, more in the arms' way), a ring
// at least as large.
TEST(Clutter, FullerAsNGrows) {
  for (uint64_t seed = 0; seed < 3; ++seed) {
    double last_area = 0;
    size_t last_ring = 0;
    for (int n = 15; n <= 40; n += 5) {
      const ClutterScene s = make(n, seed);
      double area = 0;
      for (const MovableObject& o : s.problem.movable) area += footprint_area(o);
      EXPECT_GT(area, last_area) << "N = " << n;
      EXPECT_GE(s.ring.size(), last_ring) << "N = " << n;
      last_area = area;
      last_ring = s.ring.size();
    }
  }
}

TEST(Clutter, RejectsBadObjectCounts) {
  EXPECT_THROW(make(0, 1), InputError);
  EXPECT_THROW(make(61, 1), InputError);
}

}  // namespace
}  // namespace htamp::scene
