#include "motion/table_scene.h"

#include <cmath>
#include <cstdio>

#include "geometry/ik.h"
#include "geometry/yumi_constants.h"

namespace htamp::motion {

using geometry::Pose;
using geometry::Shape;
namespace yumi = geometry::yumi;

TableScene add_table_scene(collision::CollisionWorld& world, const TableSceneParams& params) {
  TableScene scene;
  const double top = yumi::kTableTopZ;
  Pose table_pose = Pose::Identity();
  table_pose.translation() << 0.5 * (yumi::kTableMinX + yumi::kTableMaxX), 0.5 * (yumi::kTableMinY + yumi::kTableMaxY),
      0.5 * top;
  const Shape table_shape{Shape::Kind::Box,
                          {yumi::kTableMaxX - yumi::kTableMinX, yumi::kTableMaxY - yumi::kTableMinY, top}};
  scene.table = world.add_object("table", collision::ObjectKind::Obstacle,
                                 {geometry::PlacedShape{table_shape, Pose::Identity()}}, table_pose);

  Random rng(params.seed);
  auto uniform = [&](double lo, double hi) { return rng.uniform_canonical(lo, hi); };
  struct Circle {
    double x, y, r;
  };
  std::vector<Circle> placed;
  for (int i = 0; i < params.objects; ++i) {
    const bool is_box = rng.canonical() < 0.5;
    Shape shape;
    double radius;  // of the footprint's bounding circle
    const double height = uniform(0.06, 0.14);
    if (is_box) {
      shape = Shape{Shape::Kind::Box, {uniform(0.03, 0.05), uniform(0.03, 0.05), height}};
      radius = 0.5 * std::hypot(shape.dims.x(), shape.dims.y());
    } else {
      shape = Shape{Shape::Kind::Cylinder, {uniform(0.015, 0.025), height, 0}};
      radius = shape.dims.x();
    }
    const double yaw = uniform(-M_PI, M_PI);
    for (int attempt = 0; attempt < 500; ++attempt) {
      const double x = uniform(params.x_min, params.x_max), y = uniform(params.y_min, params.y_max);
      bool clear = true;
      for (const Circle& c : placed)
        if (std::hypot(c.x - x, c.y - y) < c.r + radius + params.min_gap) {
          clear = false;
          break;
        }
      if (!clear) continue;
      placed.push_back({x, y, radius});
      Pose p = Pose::Identity();
      p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      p.translation() << x, y, top + 0.5 * height;
      char name[16];
      std::snprintf(name, sizeof name, "obj_%02d", i);
      scene.objects.push_back(
          world.add_object(name, collision::ObjectKind::Movable, {geometry::PlacedShape{shape, Pose::Identity()}}, p));
      break;
    }
  }
  return scene;
}

std::vector<collision::ObjectId> objects_on_arm_side(const collision::CollisionWorld& world, geometry::Arm arm,
                                                     const std::vector<collision::ObjectId>& objects,
                                                     double far_side) {
  std::vector<collision::ObjectId> out;
  for (collision::ObjectId id : objects) {
    const double y = world.object_pose(id).translation().y();
    if (arm == geometry::Arm::Left ? y >= -far_side : y <= far_side) out.push_back(id);
  }
  return out;
}

std::optional<geometry::ArmConfig> sample_pregrasp_config(collision::CollisionWorld& world, geometry::Arm arm,
                                                          const std::vector<collision::ObjectId>& objects,
                                                          Random& rng, int tries) {
  if (objects.empty()) return std::nullopt;
  const geometry::ArmConfig keep = world.robot_state().q(arm);
  const geometry::IkSolver ik(world.model(), arm);
  std::optional<geometry::ArmConfig> found;
  for (int t = 0; t < tries && !found; ++t) {
    const collision::ObjectId id = objects[static_cast<size_t>(rng.canonical() * objects.size()) % objects.size()];
    const Pose object = world.object_pose(id);
    // Top of the object: its centre is half its height above the table.
    const double top = 2 * object.translation().z() - yumi::kTableTopZ;
    geometry::IkRequest req;
    req.target = Pose::Identity();
    // Gripper z pointing down (a rotation by pi about x), then a random yaw about the world vertical.
    req.target.linear() = Eigen::AngleAxisd(rng.canonical() * 2 * M_PI - M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                          Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    req.target.translation() << object.translation().x(), object.translation().y(), top + 0.03 + 0.04 * rng.canonical();
    req.preferred = keep;
    req.max_attempts = 16;
    req.seed = rng.bits();
    req.accept = [&](const geometry::ArmConfig& q) {
      world.set_arm(arm, q);
      return !world.check_arm(arm).collision;
    };
    const geometry::IkResult r = ik.solve(req);
    if (r.ok()) found = r.solutions.front();
  }
  world.set_arm(arm, keep);
  return found;
}

}  // namespace htamp::motion
