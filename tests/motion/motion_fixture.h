// The YuMi model, a world at the model's home posture and helpers shared by the motion tests.
#pragma once

#include <memory>
#include "core/random.h"

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "geometry/kinematics.h"
#include "geometry/model_paths.h"
#include "motion/arm_motion_planner.h"
#include "motion/ompl_logging.h"
#include "motion/table_scene.h"

namespace htamp::motion::testing {

using collision::CollisionWorld;
using geometry::Arm;
using geometry::ArmConfig;
using geometry::Pose;
using geometry::Shape;

class MotionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    quiet_ompl_logging();
    if (!model_) {
      model_ = std::make_unique<geometry::RobotModel>(
          geometry::RobotModel::from_urdf_file(geometry::default_urdf_path()));
      allowed_ = std::make_shared<collision::AllowedCollisions>(collision::compute_allowed_collisions(*model_));
    }
  }
  static CollisionWorld make_world() {
    collision::CollisionWorldOptions o;
    o.allowed = allowed_;
    CollisionWorld w(*model_, o);
    w.set_robot_state(collision::yumi_home_state());
    return w;
  }
  // A seeded table scene and a start/goal pair for the arm: top pre-grasps above two objects on its side,
  // TCPs at least 15 cm apart.
  static bool table_query(CollisionWorld& w, Arm arm, uint64_t seed, int objects, MotionQuery& q) {
    TableSceneParams sp;
    sp.objects = objects;
    sp.seed = seed;
    const TableScene scene = add_table_scene(w, sp);
    Random rng(seed);
    const std::vector<collision::ObjectId> reachable = objects_on_arm_side(w, arm, scene.objects);
    const geometry::ArmKinematics kin(w.model(), arm);
    auto a = sample_pregrasp_config(w, arm, reachable, rng);
    if (!a) return false;
    std::optional<ArmConfig> b;
    for (int i = 0; i < 10 && !b; ++i) {  // a goal at least 15 cm from the start (TCP)
      b = sample_pregrasp_config(w, arm, reachable, rng);
      if (b && (kin.tcp(*a).translation() - kin.tcp(*b).translation()).norm() < 0.15) b.reset();
    }
    if (!b) return false;
    q.arm = arm;
    q.start = *a;
    q.goal = *b;
    q.seed = seed;
    // Bounded by work, not the clock, so the answer does not depend on the machine's load (time only as a
    // far-off safety valve).
    q.iteration_budget = 20000;
    q.time_budget = 60;
    return true;
  }
  // Every segment of the path valid when checked much more finely than the planner did.
  static void expect_valid_finely(const CollisionWorld& world, const MotionQuery& q, const std::vector<ArmConfig>& path) {
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.front(), q.start);
    EXPECT_EQ(path.back(), q.goal);
    CollisionWorld copy = world;
    ArmStateChecker states(copy, q.arm);
    const geometry::ArmKinematics kin(copy.model(), q.arm);
    EdgeResolution fine;
    fine.max_joint_step = 0.005;
    fine.max_tcp_step = 0.0025;
    EdgeChecker edges(states, kin, fine);
    EXPECT_TRUE(states.valid(path.front()));
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      if (edges.valid(path[i], path[i + 1])) continue;
      // Say where and what: the first colliding state of the fine check.
      std::string what;
      for (double t : edges.checkpoints(path[i], path[i + 1])) {
        const ArmConfig x = path[i] + t * (path[i + 1] - path[i]);
        copy.set_arm(q.arm, x);
        const collision::CollisionReport r = copy.check_arm(q.arm, collision::QueryMode::AllObjects);
        if (!r.collision) continue;
        what = "t " + std::to_string(t) + ": " + copy.describe(r) + "; from start " +
               std::to_string((x - q.start).cwiseAbs().maxCoeff()) + " rad, from goal " +
               std::to_string((x - q.goal).cwiseAbs().maxCoeff()) + " rad";
        break;
      }
      ADD_FAILURE() << "segment " << i << " of " << path.size() - 1 << " invalid at the fine resolution: " << what;
    }
  }

  static inline std::unique_ptr<geometry::RobotModel> model_;
  static inline std::shared_ptr<collision::AllowedCollisions> allowed_;
};

}  // namespace htamp::motion::testing
