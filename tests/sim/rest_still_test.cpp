// Scenes compile and stand still: with the robot holding its start posture, no object drifts more than
// 1 mm in 1 s of simulated time, for the paper's cluttered tables (N = 15..40, 5 seeds), its Fig. 1
// tray/shelf scene and a stack in a tray.
#include <gtest/gtest.h>

#include "scene/clutter.h"
#include "scene/problem_yaml.h"
#include "sim/executor.h"
#include "sim/scene_builder.h"
#include "sim/verdict.h"

namespace htamp::sim {
namespace {

// Worst displacement (m) of any object over `seconds` with the robot holding still.
double worst_drift(const scene::Problem& problem, double seconds) {
  BuiltScene built = build_scene(problem);
  DataPtr d = make_data(built.model.get());
  apply_robot_start(built.model.get(), d.get(), problem, yumi_binding());
  const std::vector<ObjectPose> start = object_poses(d.get(), built.index);
  Executor ex(built.model.get(), d.get(), yumi_binding());
  ExecutionOptions opt;
  opt.settle_time = seconds;
  ExecutionResult r = ex.run(plan::HybridPlan{}, opt);
  EXPECT_FALSE(r.diverged);
  const std::vector<ObjectPose> end = object_poses(d.get(), built.index);
  double worst = 0;
  for (std::size_t i = 0; i < start.size(); ++i) worst = std::max(worst, (end[i].position - start[i].position).norm());
  return worst;
}

class ClutterRestsStill : public ::testing::TestWithParam<int> {};

TEST_P(ClutterRestsStill, FiveSeeds) {
  for (uint64_t seed = 0; seed < 5; ++seed) {
    scene::ClutterParams params;
    params.objects = GetParam();
    params.seed = seed;
    params.table = scene::Table{};
    const scene::ClutterScene clutter = scene::generate_clutter(params);
    EXPECT_LT(worst_drift(clutter.problem, 1.0), 1e-3) << "N=" << GetParam() << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(N, ClutterRestsStill, ::testing::Values(15, 20, 25, 30, 35, 40));

TEST(SceneRestsStill, PaperFigure1TrayShelfScene) {
  const std::string path = std::string(HTAMP_SOURCE_DIR) + "/domains/tray_shelf/tray_shelf.yaml";
  EXPECT_LT(worst_drift(scene::load_problem_file(path), 1.0), 1e-3);
}

TEST(SceneRestsStill, TrayStackAndCylinder) {
  const scene::Table t;  // the model's table
  std::string yaml = "name: tray_stack\ntable: {center: [" + std::to_string(t.center.x()) + ", " +
                     std::to_string(t.center.y()) + "], size: [" + std::to_string(t.size.x()) + ", " +
                     std::to_string(t.size.y()) + "], top_z: " + std::to_string(t.top_z) + "}\n" + R"(fixed:
  - {name: tray, type: tray, position: [0.40, 0.30], size: [0.12, 0.20]}
movable:
  - {name: a, size: [0.04, 0.04, 0.1], position: [0.45, -0.2]}
  - {name: b, size: [0.04, 0.04, 0.05], position: [0.45, -0.2], on: a}
  - {name: c, shape: cylinder, radius: 0.02, height: 0.08, position: [0.40, 0.30], on: tray}
goal:
  - (on b a)
)";
  EXPECT_LT(worst_drift(scene::load_problem_string(yaml, "tray_stack.yaml"), 1.0), 1e-3);
}

}  // namespace
}  // namespace htamp::sim
