// Shifted top grasps (grasps: top_offsets) are for tight places: every centred grasp is tried first.
#include <gtest/gtest.h>

#include <algorithm>

#include "reasoning/reachability.h"
#include "scene/grasps.h"

namespace htamp::reasoning {
namespace {

TEST(CandidateGrasps, ShiftedTopGraspsRankAfterEveryCentredGrasp) {
  scene::GraspPolicy policy;
  policy.top_offsets = {0, -1, 1};
  policy.side_heights = {0.5};
  scene::MovableObject m;
  m.name = "A";
  m.size = Eigen::Vector3d(0.044, 0.044, 0.08);
  m.pose.translation() = Eigen::Vector3d(0.45, -0.3, 0.14);
  const std::vector<scene::Grasp> all = scene::object_grasps(m, policy);
  const std::vector<int> order = candidate_grasps(geometry::Arm::Right, m.pose, all, 100);
  const auto first_shifted = std::find_if(order.begin(), order.end(), [&](int i) { return all[i].shift != 0; });
  ASSERT_NE(first_shifted, order.begin());
  ASSERT_NE(first_shifted, order.end());
  EXPECT_EQ(std::count_if(order.begin(), order.end(), [&](int i) { return all[i].shift != 0; }), 8);
  for (auto it = first_shifted; it != order.end(); ++it) EXPECT_NE(all[*it].shift, 0.0) << all[*it].name;
}

}  // namespace
}  // namespace htamp::reasoning
