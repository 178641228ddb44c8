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

// Left TCP about (0.457, 0.099, -0.033): below the table top (z = 0), nothing else touching.
inline ArmConfig left_below_table() {
  return config(-2.3408, -1.52859, -0.696224, -1.7543, 0.197301, -0.157478, 2.77218);
}
// Left TCP about (0.407, 0.160, 0.189), pointing down, clear of everything.
inline ArmConfig left_above_table() {
  return config(0.583319, 0.161621, 0.222363, 0.369273, -1.98417, 0.0275776, -1.47798);
}
// Left TCP about (0.368, 0.436, 0.185), another clear pose above the table.
inline ArmConfig left_above_table_2() {
  return config(-0.926462, -0.782989, 1.90046, -0.0617105, -2.30519, -0.129231, -2.61381);
}
// Left upper arm (yumi_link_3_l) inside the right arm's yumi_link_1_r while the right arm is at home.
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
  // The robot at ABB's home, no objects.
  CollisionWorld make_world(double padding = 0.0) const {
    CollisionWorldOptions o;
    o.robot_padding = padding;
    o.allowed = padding == 0.0 ? allowed_ : nullptr;
    CollisionWorld w(*model_, o);
    w.set_robot_state(abb_home_state());
    return w;
  }
  // The scene layer's table: top at z = 0, centre (0.45, 0), 0.7 x 1.2 x 0.05 m.
  static ObjectId add_table(CollisionWorld& w) {
    return w.add_object("table", ObjectKind::Obstacle, box(0.7, 1.2, 0.05), at(0.45, 0, -0.025));
  }
  const geometry::RobotModel& model() const { return *model_; }
  int link(const char* name) const { return model_->link_index(name); }

  static inline std::unique_ptr<geometry::RobotModel> model_;
  static inline std::shared_ptr<AllowedCollisions> allowed_;
};

}  // namespace htamp::collision::testing
