#include "scene/collision_scene.h"

namespace htamp::scene {

collision::ObjectId CollisionScene::id(const std::string& name) const {
  auto it = ids.find(name);
  if (it == ids.end()) throw InputError("collision scene: no object named '" + name + "'");
  return it->second;
}

std::vector<geometry::PlacedShape> movable_shapes(const MovableObject& o) {
  geometry::PlacedShape s;
  if (o.shape == ShapeKind::Box) {
    s.shape.kind = geometry::Shape::Kind::Box;
    s.shape.dims = o.size;
  } else {
    s.shape.kind = geometry::Shape::Kind::Cylinder;
    s.shape.dims = Eigen::Vector3d(o.radius(), o.height(), 0);
  }
  return {s};
}

std::vector<geometry::PlacedShape> fixed_shapes(const FixedObject& f) {
  std::vector<geometry::PlacedShape> out;
  for (const BoxPart& part : f.parts) {
    geometry::PlacedShape s;
    s.shape.kind = geometry::Shape::Kind::Box;
    s.shape.dims = part.size;
    s.origin = part.pose;
    out.push_back(s);
  }
  return out;
}

geometry::PlacedShape table_shape(const Table& t, geometry::Pose& world_T_table) {
  world_T_table = geometry::Pose::Identity();
  world_T_table.translation() = Eigen::Vector3d(t.center.x(), t.center.y(), t.top_z - 0.5 * t.thickness);
  geometry::PlacedShape s;
  s.shape.kind = geometry::Shape::Kind::Box;
  s.shape.dims = Eigen::Vector3d(t.size.x(), t.size.y(), t.thickness);
  return s;
}

geometry::RobotState start_state(const Problem& p) {
  geometry::RobotState s;
  for (int i = 0; i < geometry::kArmDof; ++i) {
    s.q(geometry::Arm::Left)[i] = p.start.left[i];
    s.q(geometry::Arm::Right)[i] = p.start.right[i];
  }
  s.gripper[geometry::arm_index(geometry::Arm::Left)] = p.start.gripper_left;
  s.gripper[geometry::arm_index(geometry::Arm::Right)] = p.start.gripper_right;
  return s;
}

CollisionScene make_collision_scene(const geometry::RobotModel& model, const Problem& p,
                                    collision::CollisionWorldOptions options) {
  CollisionScene scene{collision::CollisionWorld(model, std::move(options)), {}};
  geometry::Pose world_T_table;
  const geometry::PlacedShape table = table_shape(p.table, world_T_table);
  scene.ids["table"] = scene.world.add_object("table", collision::ObjectKind::Obstacle, {table}, world_T_table);
  for (const FixedObject& f : p.fixed)
    scene.ids[f.name] = scene.world.add_object(f.name, collision::ObjectKind::Obstacle, fixed_shapes(f), f.pose);
  for (const MovableObject& m : p.movable)
    scene.ids[m.name] = scene.world.add_object(m.name, collision::ObjectKind::Movable, movable_shapes(m), m.pose);
  scene.world.set_robot_state(start_state(p));
  return scene;
}

}  // namespace htamp::scene
