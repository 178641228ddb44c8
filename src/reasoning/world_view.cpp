#include "reasoning/world_view.h"

#include <cmath>

#include "core/seed.h"

namespace htamp::reasoning {

namespace {

uint64_t mix(uint64_t h, int64_t v) { return hash_combine(h, static_cast<uint64_t>(v)); }

int64_t q(double v, double step) { return static_cast<int64_t>(std::llround(v / step)); }

}  // namespace

uint64_t WorldView::key() const {
  uint64_t h = 0x51ed270b27a3f1c9ull;
  for (size_t i = 0; i < poses.size(); ++i) {
    h = mix(h, present[i] ? 1 : 0);
    if (!present[i]) continue;
    const Eigen::Vector3d t = poses[i].translation();
    for (int k = 0; k < 3; ++k) h = mix(h, q(t[k], 1e-4));
    h = mix(h, q(std::atan2(poses[i].linear()(1, 0), poses[i].linear()(0, 0)), 1e-4));
  }
  for (const ArmConfig& a : arm)
    for (int k = 0; k < geometry::kArmDof; ++k) h = mix(h, q(a[k], 1e-4));
  return h;
}

uint64_t WorldView::local_key(int object, const Pose& at, Arm arm, double radius) const {
  const Eigen::Vector2d c = at.translation().head<2>();
  return query_key(object, at, arm, [&](int, const Pose& p) {
    return radius >= 0 && (p.translation().head<2>() - c).squaredNorm() <= radius * radius;
  });
}

uint64_t WorldView::query_key(int object, const Pose& at, Arm arm, const std::function<bool(int, const Pose&)>& counts,
                              bool with_other_arm) const {
  uint64_t h = 0x2f6b1d3c8e9a4057ull ^ static_cast<uint64_t>(object);
  auto add_pose = [&](const Pose& p) {
    const Eigen::Vector3d t = p.translation();
    for (int k = 0; k < 3; ++k) h = mix(h, q(t[k], 1e-4));
    h = mix(h, q(std::atan2(p.linear()(1, 0), p.linear()(0, 0)), 1e-4));
  };
  add_pose(at);
  for (size_t i = 0; i < poses.size(); ++i) {
    if (static_cast<int>(i) == object || !present[i] || !counts(static_cast<int>(i), poses[i])) continue;
    h = mix(h, static_cast<int64_t>(i));
    add_pose(poses[i]);
  }
  if (!with_other_arm) return h;
  const ArmConfig& other = this->arm[geometry::arm_index(geometry::other_arm(arm))];
  for (int k = 0; k < geometry::kArmDof; ++k) h = mix(h, q(other[k], 1e-4));
  return h;
}

ArmConfig to_config(const std::array<double, 7>& v) {
  ArmConfig c;
  for (int k = 0; k < geometry::kArmDof; ++k) c[k] = v[k];
  return c;
}

ArmConfig home_config(Arm arm) {
  return to_config(arm == Arm::Left ? geometry::yumi::kHomeLeft : geometry::yumi::kHomeRight);
}

bool other_arm_home(const WorldView& w, Arm arm) {
  const Arm other = geometry::other_arm(arm);
  return w.arm[geometry::arm_index(other)] == home_config(other);
}

WorldView with_other_arm_home(WorldView w, Arm arm) {
  const Arm other = geometry::other_arm(arm);
  w.arm[geometry::arm_index(other)] = home_config(other);
  return w;
}

WorldView initial_world(const scene::Problem& problem) {
  WorldView w;
  for (const scene::MovableObject& m : problem.movable) {
    w.poses.push_back(m.pose);
    w.present.push_back(true);
  }
  w.arm[0] = to_config(problem.start.left);
  w.arm[1] = to_config(problem.start.right);
  return w;
}

void apply_world(const WorldView& view, const scene::Problem& problem, scene::CollisionScene& scene) {
  Pose away = Pose::Identity();
  for (size_t i = 0; i < problem.movable.size(); ++i) {
    const collision::ObjectId id = scene.id(problem.movable[i].name);
    if (scene.world.holder(id)) scene.world.detach(id);
    // Absent objects go far below the floor, each at its own place so they never meet.
    away.translation() = Eigen::Vector3d(10.0 + 0.5 * static_cast<double>(i), 0, -10.0);
    scene.world.set_object_pose(id, view.present[i] ? view.poses[i] : away);
  }
  scene.world.set_arm(Arm::Left, view.arm[0]);
  scene.world.set_arm(Arm::Right, view.arm[1]);
}

}  // namespace htamp::reasoning
