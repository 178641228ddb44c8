// The repository's YuMi model and hand-picked configurations for the collision tests.
// The configurations were found once by seeded search and are written out; each test also asserts the
// FK facts it relies on, so a model change that moves them shows up as a clear failure.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "geometry/kinematics.h"
#include "geometry/model_paths.h"

namespace htamp::collision::testing {

using geometry::Arm;
using geometry::ArmConfig;
using geometry::Pose;
using geometry::Shape;

inline ArmConfig config(double a, double b, double c, double d, double e, double f, double g) {
  ArmConfig q;
  q << a, b, c, d, e, f, g;
  return q;
}

// Left TCP about (0.340, 0.189, 0.067), pointing down into the table (top at z = 0.1); nothing else touching.
inline ArmConfig left_below_table() {
  return config(-1.33841, -2.13364, 1.3656, 0.455623, 3.22517, 1.22198, 3.22644);
}
// Left TCP about (0.341, 0.183, 0.241), pointing down, clear of everything.
inline ArmConfig left_above_table() {
  return config(-0.495496, -0.341224, 1.39464, 0.91061, 3.29667, 0.560841, -3.62398);
}
// Left TCP about (0.436, 0.095, 0.243), another clear pose above the table.
inline ArmConfig left_above_table_2() {
  return config(-0.403262, 0.0900372, 0.78831, 0.391149, 1.31496, 0.71768, -3.17155);
}
// Left upper arm (yumi_link_3_l) inside the right arm's yumi_link_1_r while the right arm is folded.
inline ArmConfig left_into_right_shoulder() {
  return config(2.35688, -1.66524, 1.28167, 0.528732, 0.97371, 0.0318113, -1.53055);
}

inline std::vector<geometry::PlacedShape> box(double x, double y, double z) {
  return {geometry::PlacedShape{Shape{Shape::Kind::Box, {x, y, z}}, Pose::Identity()}};
}
inline std::vector<geometry::PlacedShape> cylinder(double radius, double height) {
  return {geometry::PlacedShape{Shape{Shape::Kind::Cylinder, {radius, height, 0}}, Pose::Identity()}};
}
inline Pose at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() << x, y, z;
  return p;
}

class YumiTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!model_) {
      model_ = std::make_unique<geometry::RobotModel>(
          geometry::RobotModel::from_urdf_file(geometry::default_urdf_path()));
      allowed_ = std::make_shared<AllowedCollisions>(compute_allowed_collisions(*model_));
    }
  }
  // The robot in ABB's folded posture (the configurations below were picked with it), no objects.
  CollisionWorld make_world(double padding = 0.0) const {
    CollisionWorldOptions o;
    o.robot_padding = padding;
    o.allowed = padding == 0.0 ? allowed_ : nullptr;
    CollisionWorld w(*model_, o);
    w.set_robot_state(abb_folded_state());
    return w;
  }
  // The table of mjcf/yumi.xml: top at z = 0.1, x 0.16 .. 0.76, y -0.5 .. 0.5.
  static constexpr double kTop = 0.1;
  static ObjectId add_table(CollisionWorld& w) {
    return w.add_object("table", ObjectKind::Obstacle, box(0.6, 1.0, 0.1), at(0.46, 0, 0.05));
  }
  const geometry::RobotModel& model() const { return *model_; }
  int link(const char* name) const { return model_->link_index(name); }

  static inline std::unique_ptr<geometry::RobotModel> model_;
  static inline std::shared_ptr<AllowedCollisions> allowed_;
};

}  // namespace htamp::collision::testing
