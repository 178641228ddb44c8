// The exact boxes of rotated primitives: they must contain the primitive and be tight.
#include <gtest/gtest.h>

#include "collision/aabb.h"

namespace htamp::collision {
namespace {

using geometry::Pose;
using geometry::Shape;

TEST(Aabb, AxisAlignedBoxIsItself) {
  Shape box{Shape::Kind::Box, {0.2, 0.4, 0.6}};
  Pose p = Pose::Identity();
  p.translation() << 1, 2, 3;
  const Aabb b = shape_aabb(box, p);
  EXPECT_NEAR(b.lo.x(), 0.9, 1e-12);
  EXPECT_NEAR(b.hi.y(), 2.2, 1e-12);
  EXPECT_NEAR(b.hi.z(), 3.3, 1e-12);
}

TEST(Aabb, TiltedCylinderIsTight) {
  // A cylinder lying along x (axis z rotated onto x): extent x = half length, y and z = radius.
  Shape cyl{Shape::Kind::Cylinder, {0.05, 0.4, 0}};
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Aabb b = shape_aabb(cyl, p);
  EXPECT_NEAR(b.hi.x(), 0.2, 1e-9);
  EXPECT_NEAR(b.hi.y(), 0.05, 1e-9);
  EXPECT_NEAR(b.hi.z(), 0.05, 1e-9);
}

TEST(Aabb, CapsuleIncludesCaps) {
  Shape cap{Shape::Kind::Capsule, {0.05, 0.4, 0}};
  const Aabb b = shape_aabb(cap, Pose::Identity());
  EXPECT_NEAR(b.hi.z(), 0.25, 1e-12);
  EXPECT_NEAR(b.lo.x(), -0.05, 1e-12);
}

TEST(Aabb, OverlapAndDistance) {
  const Aabb a{{0, 0, 0}, {1, 1, 1}}, b{{2, 0, 0}, {3, 1, 1}}, c{{0.5, 0.5, 0.5}, {2, 2, 2}};
  EXPECT_FALSE(a.overlaps(b));
  EXPECT_TRUE(a.overlaps(c));
  EXPECT_NEAR(a.distance_lower_bound(b), 1.0, 1e-12);
  EXPECT_EQ(a.distance_lower_bound(c), 0.0);
  EXPECT_TRUE(Aabb{}.empty());
}

}  // namespace
}  // namespace htamp::collision
