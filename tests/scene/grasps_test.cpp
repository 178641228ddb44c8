// The grasp set: the centred top grasps every scene has, and the shifted ones a problem may ask for
// (grasps: top_offsets), which keep the fingers on the top face.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene/grasps.h"
#include "scene/problem_yaml.h"

namespace htamp::scene {
namespace {

MovableObject box(double x, double y, double z) {
  MovableObject m;
  m.name = std::string(1, 'A');
  m.size = Eigen::Vector3d(x, y, z);
  m.pose.translation() = Eigen::Vector3d(0.45, -0.3, 0.1 + 0.5 * z);
  return m;
}

std::vector<Grasp> tops(const std::vector<Grasp>& all) {
  std::vector<Grasp> out;
  for (const Grasp& g : all)
    if (g.kind == Grasp::Kind::Top) out.push_back(g);
  return out;
}

TEST(Grasps, DefaultPolicyHasOnlyCentredTopGrasps) {
  const std::vector<Grasp> t = tops(object_grasps(box(0.044, 0.044, 0.08), GraspPolicy{}));
  ASSERT_EQ(t.size(), 4u);  // two closing directions, two rolls
  for (const Grasp& g : t) {
    EXPECT_EQ(g.shift, 0.0);
    EXPECT_NEAR(g.object_T_tcp.translation().head<2>().norm(), 0.0, 1e-12) << g.name;
    EXPECT_EQ(g.name.find("_s"), std::string::npos) << g.name;
  }
}

TEST(Grasps, ShiftedTopGraspsKeepTheFingersOnTheFace) {
  GraspPolicy policy;
  policy.top_offsets = {0, -1, 1};
  const GripperGeometry gripper;
  const MovableObject m = box(0.044, 0.030, 0.08);
  const std::vector<Grasp> t = tops(object_grasps(m, policy, gripper));
  ASSERT_EQ(t.size(), 12u);
  int shifted = 0;
  for (const Grasp& g : t) {
    const Eigen::Vector3d p = g.object_T_tcp.translation();
    const Eigen::Vector3d closing = g.object_T_tcp.linear().col(0);
    const Eigen::Vector3d across = g.object_T_tcp.linear().col(1);
    // The TCP moves across the fingers' plane only, never along the closing direction or the height.
    EXPECT_NEAR(p.dot(closing), 0.0, 1e-12) << g.name;
    EXPECT_NEAR(std::abs(p.dot(across)), std::abs(g.shift), 1e-12) << g.name;
    EXPECT_NEAR(p.z(), 0.04 - gripper.tcp_depth, 1e-12) << g.name;
    // The face's half extent across the fingers, less the fingers' half width.
    const double half = 0.5 * (std::abs(across.x()) > 0.5 ? m.size.x() : m.size.y());
    if (g.shift != 0) {
      ++shifted;
      EXPECT_NEAR(std::abs(g.shift), half - gripper.finger_half_width, 1e-12) << g.name;
      EXPECT_NE(g.name.find("_s"), std::string::npos) << g.name;
    }
  }
  EXPECT_EQ(shifted, 8);
}

TEST(Grasps, CylindersAndNarrowFacesGetNoShift) {
  GraspPolicy policy;
  policy.top_offsets = {0, -1, 1};
  MovableObject c = box(0.04, 0.04, 0.1);
  c.shape = ShapeKind::Cylinder;
  for (const Grasp& g : tops(object_grasps(c, policy))) EXPECT_EQ(g.shift, 0.0) << g.name;
  // 20 mm across the fingers: narrower than the fingers themselves, so no room to shift.
  for (const Grasp& g : tops(object_grasps(box(0.02, 0.02, 0.1), policy))) EXPECT_EQ(g.shift, 0.0) << g.name;
}

TEST(Grasps, TopOffsetsAreWrittenAndReadBack) {
  const Problem p = load_problem_string(
      "name: s\ngrasps: {top_offsets: [0, -0.5, 1]}\nmovable:\n  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2]}\n",
      "s.yaml");
  EXPECT_EQ(p.grasps.top_offsets, (std::vector<double>{0, -0.5, 1}));
  const Problem q = load_problem_string(write_problem_yaml(p), "written.yaml");
  EXPECT_EQ(q.grasps.top_offsets, p.grasps.top_offsets);
  // A problem without the key writes none (scenes written before it keep their text and hash).
  const Problem d = load_problem_string("name: s\nmovable:\n  - {name: A, size: [0.04, 0.04, 0.1], position: [0.45, -0.2]}\n", "d.yaml");
  EXPECT_EQ(write_problem_yaml(d).find("top_offsets"), std::string::npos);
}

}  // namespace
}  // namespace htamp::scene
