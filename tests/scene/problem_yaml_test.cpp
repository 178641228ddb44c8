// The problem format: loading, expansion of trays and shelves, validation errors with file:line, and the
// writer's round trip.
#include <gtest/gtest.h>

#include "scene/problem_yaml.h"
#include "scene/support.h"

namespace htamp::scene {
namespace {

const char* kSmall = R"(name: small
table: {center: [0.45, 0.0], size: [0.7, 1.2], top_z: 0.0, thickness: 0.05}
fixed:
  - {name: tray, type: tray, position: [0.40, 0.30], size: [0.12, 0.20], capacity: 2}
  - {name: shelf, type: shelf, position: [0.55, 0.45], size: [0.15, 0.2, 0.3], levels: [shelf1, shelf2]}
regions:
  - {name: middle, center: [0.45, 0.0], size: [0.06, 0.06], capacity: 1, stacking: false}
movable:
  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2], mass: 0.1}
  - {name: B, size: [0.04, 0.04, 0.05], position: [0.45, -0.2], on: A}
  - {name: C, shape: cylinder, radius: 0.02, height: 0.08, position: [0.40, 0.30], on: tray}
  - {name: D, size: [0.04, 0.04, 0.08], position: [0.45, 0.0]}
  - {name: E, size: [0.03, 0.03, 0.05], position: [0.54, 0.45], on: shelf2}
goal:
  - (on-region A tray)
  - (on B A)
  - (in-region C shelf2)
  - (holding ?arm D)
)";

TEST(ProblemYaml, LoadsAndExpands) {
  const Problem p = load_problem_string(kSmall, "small.yaml");
  ASSERT_EQ(p.movable.size(), 5u);
  EXPECT_NEAR(p.find_movable("A")->pose.translation().z(), 0.05, 1e-12);
  EXPECT_NEAR(p.find_movable("B")->pose.translation().z(), 0.125, 1e-12);
  EXPECT_EQ(p.find_movable("B")->support, "A");
  EXPECT_EQ(p.find_movable("C")->support, "tray");
  EXPECT_NEAR(p.find_movable("C")->pose.translation().z(), 0.01 + 0.04, 1e-12);
  EXPECT_EQ(p.find_movable("E")->support, "shelf");
  const Region* tray = p.find_region("tray");
  ASSERT_NE(tray, nullptr);
  EXPECT_EQ(tray->capacity, 2);
  EXPECT_NEAR(tray->size.x(), 0.10, 1e-12);
  ASSERT_NE(p.find_region("shelf2"), nullptr);
  EXPECT_GT(p.find_region("shelf2")->pose.translation().z(), p.find_region("shelf1")->pose.translation().z());
  EXPECT_EQ(objects_on_region(p, *p.find_region("middle")).size(), 1u);
  ASSERT_EQ(p.goal.size(), 4u);
  EXPECT_EQ(p.goal[2].to_string(), "(in-region C shelf2)");
}

TEST(ProblemYaml, WriterRoundTrips) {
  const Problem p = load_problem_string(kSmall, "small.yaml");
  const std::string text = write_problem_yaml(p);
  const Problem q = load_problem_string(text, "written.yaml");
  EXPECT_EQ(write_problem_yaml(q), text);
  ASSERT_EQ(q.movable.size(), p.movable.size());
  for (size_t i = 0; i < p.movable.size(); ++i) {
    EXPECT_EQ(q.movable[i].name, p.movable[i].name);
    EXPECT_TRUE(q.movable[i].pose.isApprox(p.movable[i].pose, 1e-9));
    EXPECT_EQ(q.movable[i].support, p.movable[i].support);
  }
  EXPECT_EQ(q.regions.size(), p.regions.size());
}

}  // namespace
}  // namespace htamp::scene
