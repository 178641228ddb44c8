#include "collision/allowed_collisions.h"

#include <map>
#include <numeric>

#include "core/random.h"
#include "collision/collision_world.h"
#include "geometry/yumi_constants.h"

namespace htamp::collision {

using geometry::Arm;
using geometry::JointInfo;

namespace {

constexpr double kMaxGripperOpening = 0.025;  // m per finger (geometry::RobotState)

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

geometry::RobotState yumi_home_state() {
  namespace yumi = geometry::yumi;
  geometry::RobotState s;
  s.q(Arm::Left) = Eigen::Map<const geometry::ArmConfig>(yumi::kHomeLeft.data());
  s.q(Arm::Right) = Eigen::Map<const geometry::ArmConfig>(yumi::kHomeRight.data());
  s.gripper[0] = s.gripper[1] = yumi::kHomeGripper;
  return s;
}

geometry::RobotState abb_folded_state() {
  constexpr double deg = 3.14159265358979323846 / 180.0;
  geometry::RobotState s;
  // Chain order ABB 1, 2, 7, 3, 4, 5, 6.
  s.q(Arm::Left) << 0, -130 * deg, 135 * deg, 30 * deg, 0, 40 * deg, 0;
  s.q(Arm::Right) << 0, -130 * deg, -135 * deg, 30 * deg, 0, 40 * deg, 0;
  s.gripper[0] = s.gripper[1] = kMaxGripperOpening;
  return s;
}

int AllowedCollisions::allowed_pair_count() const {
  int count = 0;
  for (int a = 0; a < n_; ++a)
    for (int b = a + 1; b < n_; ++b) count += allowed(a, b) ? 1 : 0;
  return count;
}

std::vector<int> gripper_links(const geometry::RobotModel& model, Arm arm) {
  const int flange = model.arm(arm).flange_link;
  std::vector<int> out;
  if (flange < 0) return out;
  out.push_back(flange);
  // Breadth-first over the joints: every link whose parent is already in the gripper joins it.
  for (size_t i = 0; i < out.size(); ++i)
    for (const JointInfo& j : model.joints())
      if (j.parent_link == out[i] && j.child_link >= 0) out.push_back(j.child_link);
  return out;
}

AllowedCollisions structural_allowed_collisions(const geometry::RobotModel& model) {
  const int n = static_cast<int>(model.links().size());
  AllowedCollisions acm(n);
  // Links welded together by fixed joints move as one body.
  std::vector<int> group(n);
  std::iota(group.begin(), group.end(), 0);
  for (const JointInfo& j : model.joints())
    if (j.type == JointInfo::Type::Fixed && j.parent_link >= 0 && j.child_link >= 0)
      group[find_root(group, j.child_link)] = find_root(group, j.parent_link);
  std::vector<int> root(n);
  for (int l = 0; l < n; ++l) root[l] = find_root(group, l);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (root[a] == root[b]) acm.allow(a, b);
  // Bodies joined by one moving joint touch at that joint by construction.
  for (const JointInfo& j : model.joints()) {
    if (j.type == JointInfo::Type::Fixed || j.parent_link < 0 || j.child_link < 0) continue;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        if (a != b && root[a] == root[j.parent_link] && root[b] == root[j.child_link]) acm.allow(a, b);
  }
  // Hand and fingers of one gripper touch each other when it closes.
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const std::vector<int> g = gripper_links(model, arm);
    for (size_t i = 0; i < g.size(); ++i)
      for (size_t k = i + 1; k < g.size(); ++k) acm.allow(g[i], g[k]);
  }
  return acm;
}

AllowedCollisions compute_allowed_collisions(const geometry::RobotModel& model,
                                             const AllowedCollisionOptions& options) {
  auto structural = std::make_shared<AllowedCollisions>(structural_allowed_collisions(model));
  CollisionWorldOptions world_options;
  world_options.robot_padding = options.robot_padding;
  world_options.allowed = structural;
  CollisionWorld world(model, world_options);
  AllowedCollisions acm = *structural;

  std::vector<geometry::RobotState> references = options.reference_states;
  if (references.empty()) references = {yumi_home_state(), abb_folded_state()};
  for (const geometry::RobotState& s : references) {
    world.set_robot_state(s);
    for (const auto& [a, b] : world.robot_contacts()) acm.allow(a, b);
  }

  Random rng(options.seed);
  std::map<std::pair<int, int>, int> hits;
  for (int i = 0; i < options.samples; ++i) {
    geometry::RobotState s;
    for (Arm a : {Arm::Left, Arm::Right}) {
      const geometry::ArmChain& c = model.arm(a);
      for (int k = 0; k < geometry::kArmDof; ++k) s.q(a)[k] = c.lower[k] + rng.canonical() * (c.upper[k] - c.lower[k]);
      s.gripper[geometry::arm_index(a)] = rng.canonical() * kMaxGripperOpening;
    }
    world.set_robot_state(s);
    for (const auto& pair : world.robot_contacts()) ++hits[pair];
  }
  for (const auto& [pair, count] : hits)
    if (count >= options.always_fraction * options.samples) acm.allow(pair.first, pair.second);
  return acm;
}

}  // namespace htamp::collision
