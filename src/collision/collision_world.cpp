#include "collision/collision_world.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "collision/aabb.h"
#include "collision/fcl_shapes.h"
#include "core/error.h"
#include "geometry/kinematics.h"

namespace htamp::collision {

using geometry::Arm;
using geometry::ArmConfig;
using geometry::Pose;

namespace {

// One primitive with its place on its owner and in the world.
struct ShapeInstance {
  std::shared_ptr<const fcl::CollisionGeometryd> geom;  // immutable, shared by copies of the world
  geometry::Shape shape;                                // as checked (padded or shrunk)
  Pose local = Pose::Identity();                        // owner_T_shape
  Pose world = Pose::Identity();                        // world_T_shape
  Aabb box;
};

// A rigid set of primitives: one robot link or one object.
struct Body {
  std::vector<ShapeInstance> shapes;
  Aabb box;  // union of the shapes' boxes

  void place(const Pose& world_T_owner) {
    box = Aabb{};
    for (ShapeInstance& s : shapes) {
      s.world = world_T_owner * s.local;
      s.box = shape_aabb(s.shape, s.world);
      box.merge(s.box);
    }
  }
};

Body make_body(const std::vector<geometry::PlacedShape>& shapes, double grow) {
  Body b;
  b.shapes.reserve(shapes.size());
  for (const geometry::PlacedShape& ps : shapes) {
    ShapeInstance s;
    s.shape = inflated(ps.shape, grow);
    s.geom = make_fcl_geometry(s.shape);
    s.local = ps.origin;
    b.shapes.push_back(std::move(s));
  }
  return b;
}

bool shapes_collide(const ShapeInstance& a, const ShapeInstance& b) {
  fcl::CollisionRequestd request;  // one contact, no contact details: the cheapest yes/no
  fcl::CollisionResultd result;
  return fcl::collide(a.geom.get(), a.world, b.geom.get(), b.world, request, result) > 0;
}

bool bodies_collide(const Body& a, const Body& b) {
  if (!a.box.overlaps(b.box)) return false;
  for (const ShapeInstance& sa : a.shapes) {
    if (!sa.box.overlaps(b.box)) continue;
    for (const ShapeInstance& sb : b.shapes)
      if (sa.box.overlaps(sb.box) && shapes_collide(sa, sb)) return true;
  }
  return false;
}

// Closer than margin (or touching). Only shape pairs whose boxes come within the margin reach fcl::distance,
// which also reports overlap (as a negative distance), so one call per pair decides.
bool bodies_within(const Body& a, const Body& b, double margin) {
  if (margin <= 0) return bodies_collide(a, b);
  if (a.box.distance_lower_bound(b.box) >= margin) return false;
  for (const ShapeInstance& sa : a.shapes) {
    if (sa.box.distance_lower_bound(b.box) >= margin) continue;
    for (const ShapeInstance& sb : b.shapes) {
      if (sa.box.distance_lower_bound(sb.box) >= margin) continue;
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      if (fcl::distance(sa.geom.get(), sa.world, sb.geom.get(), sb.world, request, result) < margin) return true;
    }
  }
  return false;
}

// Smallest distance between two bodies if below best (else best); 0 when they touch.
double bodies_distance(const Body& a, const Body& b, double best) {
  if (a.box.distance_lower_bound(b.box) >= best) return best;
  for (const ShapeInstance& sa : a.shapes) {
    if (sa.box.distance_lower_bound(b.box) >= best) continue;
    for (const ShapeInstance& sb : b.shapes) {
      if (sa.box.distance_lower_bound(sb.box) >= best) continue;
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      const double d = fcl::distance(sa.geom.get(), sa.world, sb.geom.get(), sb.world, request, result);
      if (d <= 0) return 0;
      best = std::min(best, d);
    }
  }
  return best;
}

struct LinkEntry {
  int link = -1;       // RobotModel link index
  int arm = -1;        // arm_index, or -1 for a body link
  int chain_pos = -1;  // position in ArmChain::links (arm links only)
  bool gripper = false;
  Body body;
};

struct ObjectEntry {
  bool live = false;
  std::string name;
  ObjectKind kind = ObjectKind::Movable;
  Pose pose = Pose::Identity();          // world_T_object
  int holder = -1;                       // arm_index holding it, or -1
  Pose tcp_T_object = Pose::Identity();  // while held
  int env_slot = -1;                     // index into the free-object arrays while not held
  Body body;
  // Movable objects with CollisionWorldOptions::robot_clearance: the body grown by it, what robot links
  // are checked against while the object is free (placed only then).
  Body robot_body;
  const Body& against_robot() const { return robot_body.shapes.empty() ? body : robot_body; }
};

// Collects what a query finds and says when it may stop.
struct Hits {
  QueryMode mode;
  CollisionReport report;

  bool done() const { return mode == QueryMode::FirstHit && report.collision; }
  bool knows(ObjectId id) const {
    return std::find(report.movable.begin(), report.movable.end(), id) != report.movable.end() ||
           std::find(report.obstacles.begin(), report.obstacles.end(), id) != report.obstacles.end();
  }
  void object(ObjectId id, ObjectKind kind) {
    report.collision = true;
    (kind == ObjectKind::Movable ? report.movable : report.obstacles).push_back(id);
  }
  void robot(int link_a, int link_b) {
    report.collision = true;
    if (!report.robot) {
      report.robot = true;
      report.robot_link_a = link_a;
      report.robot_link_b = link_b;
    }
  }
  CollisionReport finish() {
    std::sort(report.movable.begin(), report.movable.end());
    std::sort(report.obstacles.begin(), report.obstacles.end());
    return std::move(report);
  }
};

}  // namespace

struct CollisionWorld::Impl {
  const geometry::RobotModel* model;
  CollisionWorldOptions options;
  std::shared_ptr<const AllowedCollisions> allowed;
  std::vector<geometry::ArmKinematics> kin;  // indexed by arm_index
  geometry::RobotState state;
  std::vector<Pose> pose_scratch;

  std::vector<LinkEntry> links;                // links with collision geometry
  std::vector<int> arm_entries[2];             // entries moved by each arm
  std::vector<int> body_entries;               // entries of links no arm moves
  std::vector<std::pair<int, int>> intra[2];   // checked pairs within an arm, and arm vs body
  std::vector<std::pair<int, int>> cross;      // checked pairs left arm vs right arm
  int tcp_chain_pos[2] = {-1, -1};

  std::vector<ObjectEntry> objects;  // indexed by ObjectId
  std::vector<ObjectId> free_ids;
  std::unordered_map<std::string, ObjectId> by_name;
  // Free (not held) objects and obstacles, dense, with copies of their boxes for a cache-friendly scan.
  std::vector<ObjectId> env_ids;
  std::vector<Aabb> env_boxes;
  std::vector<ObjectId> held[2];

  Impl(const geometry::RobotModel& m, CollisionWorldOptions o) : model(&m), options(std::move(o)) {
    kin.emplace_back(m, Arm::Left);
    kin.emplace_back(m, Arm::Right);
    allowed = options.allowed;
    if (!allowed) {
      AllowedCollisionOptions acm;
      acm.robot_padding = options.robot_padding;
      allowed = std::make_shared<AllowedCollisions>(compute_allowed_collisions(m, acm));
    }
    if (allowed->size() != static_cast<int>(m.links().size()))
      throw std::invalid_argument("CollisionWorld: allowed-collision matrix does not match the model's links");
    build_robot();
    place_body_links();
    for (int arm = 0; arm < 2; ++arm) set_arm(arm, state.arm[arm], state.gripper[arm]);
  }

  void build_robot() {
    const auto& model_links = model->links();
    std::vector<int> arm_of(model_links.size(), -1), chain_pos(model_links.size(), -1);
    std::vector<bool> in_gripper(model_links.size(), false);
    for (Arm a : {Arm::Left, Arm::Right}) {
      const geometry::ArmChain& chain = model->arm(a);
      for (size_t i = 0; i < chain.links.size(); ++i) {
        arm_of[chain.links[i]] = geometry::arm_index(a);
        chain_pos[chain.links[i]] = static_cast<int>(i);
        if (chain.links[i] == chain.tcp_link) tcp_chain_pos[geometry::arm_index(a)] = static_cast<int>(i);
      }
      for (int l : gripper_links(*model, a)) in_gripper[l] = true;
    }
    for (size_t l = 0; l < model_links.size(); ++l) {
      if (model_links[l].collision.empty()) continue;
      LinkEntry e;
      e.link = static_cast<int>(l);
      e.arm = arm_of[l];
      e.chain_pos = chain_pos[l];
      e.gripper = in_gripper[l];
      e.body = make_body(model_links[l].collision, options.robot_padding);
      const int index = static_cast<int>(links.size());
      (e.arm < 0 ? body_entries : arm_entries[e.arm]).push_back(index);
      links.push_back(std::move(e));
    }
    auto add_pair = [&](std::vector<std::pair<int, int>>& out, int a, int b) {
      if (!allowed->allowed(links[a].link, links[b].link)) out.emplace_back(a, b);
    };
    for (int arm = 0; arm < 2; ++arm) {
      const std::vector<int>& mine = arm_entries[arm];
      for (size_t i = 0; i < mine.size(); ++i) {
        for (size_t j = i + 1; j < mine.size(); ++j) add_pair(intra[arm], mine[i], mine[j]);
        for (int b : body_entries) add_pair(intra[arm], mine[i], b);
      }
    }
    for (int a : arm_entries[0])
      for (int b : arm_entries[1]) add_pair(cross, a, b);
  }

  // Body links never move: placed once, from the whole-robot FK.
  void place_body_links() {
    geometry::link_poses(*model, state, pose_scratch);
    for (int index : body_entries) links[index].body.place(pose_scratch[links[index].link]);
  }

  Pose tcp(int arm) const { return kin[arm].tcp(state.arm[arm]); }

  void set_arm(int arm, const ArmConfig& q, double gripper) {
    state.arm[arm] = q;
    state.gripper[arm] = gripper;
    kin[arm].arm_link_poses(q, gripper, pose_scratch);
    for (int index : arm_entries[arm]) {
      LinkEntry& e = links[index];
      e.body.place(pose_scratch[e.chain_pos]);
    }
    if (!held[arm].empty()) {
      const Pose world_T_tcp = tcp_chain_pos[arm] >= 0 ? pose_scratch[tcp_chain_pos[arm]] : tcp(arm);
      for (ObjectId id : held[arm]) {
        ObjectEntry& o = objects[id];
        o.pose = world_T_tcp * o.tcp_T_object;
        o.body.place(o.pose);
      }
    }
  }

  ObjectEntry& object(ObjectId id) { return const_cast<ObjectEntry&>(std::as_const(*this).object(id)); }
  const ObjectEntry& object(ObjectId id) const {
    if (id < 0 || id >= static_cast<int>(objects.size()) || !objects[id].live)
      throw std::invalid_argument("CollisionWorld: no object with id " + std::to_string(id));
    return objects[id];
  }

  void env_insert(ObjectId id) {
    ObjectEntry& o = objects[id];
    if (!o.robot_body.shapes.empty()) o.robot_body.place(o.pose);
    o.env_slot = static_cast<int>(env_ids.size());
    env_ids.push_back(id);
    env_boxes.push_back(o.body.box);
  }
  void env_erase(ObjectId id) {
    ObjectEntry& o = objects[id];
    const int slot = o.env_slot;
    const int last = static_cast<int>(env_ids.size()) - 1;
    if (slot != last) {
      env_ids[slot] = env_ids[last];
      env_boxes[slot] = env_boxes[last];
      objects[env_ids[slot]].env_slot = slot;
    }
    env_ids.pop_back();
    env_boxes.pop_back();
    o.env_slot = -1;
  }
  void release(ObjectId id) {
    ObjectEntry& o = objects[id];
    if (o.holder < 0) return;
    auto& list = held[o.holder];
    list.erase(std::find(list.begin(), list.end(), id));
    o.holder = -1;
  }

  // --- query pieces ---

  // The checked arm's links (and held objects) against the free objects and obstacles.
  void arm_vs_env(int arm, bool with_held, double margin, Hits& hits) const {
    Aabb arm_box;
    for (int index : arm_entries[arm]) arm_box.merge(links[index].body.box);
    if (with_held)
      for (ObjectId id : held[arm]) arm_box.merge(objects[id].body.box);
    arm_box.lo.array() -= margin + options.robot_clearance;
    arm_box.hi.array() += margin + options.robot_clearance;
    for (size_t k = 0; k < env_ids.size(); ++k) {
      if (!env_boxes[k].overlaps(arm_box)) continue;
      const ObjectId id = env_ids[k];
      if (hits.knows(id)) continue;
      const ObjectEntry& o = objects[id];
      bool hit = false;
      for (int index : arm_entries[arm])
        if (bodies_within(links[index].body, o.against_robot(), margin)) {
          hit = true;
          break;
        }
      if (!hit && with_held)
        for (ObjectId h : held[arm])
          if (bodies_within(objects[h].body, o.body, margin)) {
            hit = true;
            break;
          }
      if (hit) {
        hits.object(id, o.kind);
        if (hits.done()) return;
      }
    }
  }

  void pairs_check(const std::vector<std::pair<int, int>>& pairs, double margin, Hits& hits) const {
    for (const auto& [a, b] : pairs)
      if (bodies_within(links[a].body, links[b].body, margin)) {
        hits.robot(links[a].link, links[b].link);
        return;  // one robot pair is all a report keeps
      }
  }

  // A held object against every robot link except its own gripper (the other arm's links with the margin).
  bool held_vs_robot(ObjectId id, int holder_arm, double margin, int& link_hit) const {
    const Body& b = objects[id].body;
    for (const LinkEntry& e : links) {
      if (e.arm == holder_arm && e.gripper) continue;
      const bool other_arm = e.arm >= 0 && e.arm != holder_arm;
      if (bodies_within(b, e.body, other_arm ? margin : 0.0)) {
        link_hit = e.link;
        return true;
      }
    }
    return false;
  }

  CollisionReport check_robot(const RobotQuery& q) const {
    Hits hits{q.mode, {}};
    const bool checked[2] = {q.arm[0], q.arm[1]};
    if (q.environment)
      for (int arm = 0; arm < 2 && !hits.done(); ++arm)
        if (checked[arm]) arm_vs_env(arm, q.held, q.margin, hits);
    if (q.robot && !hits.done()) robot_vs_robot(checked, q.held, q.margin, hits);
    return hits.finish();
  }

  // The margin applies between the arms only: within an arm and against the body some pairs sit closer than
  // any useful margin by construction (the wrist and the gripper at home are 1 mm apart).
  void robot_vs_robot(const bool checked[2], bool with_held, double margin, Hits& hits) const {
    for (int arm = 0; arm < 2; ++arm) {
      if (!checked[arm]) continue;
      pairs_check(intra[arm], 0.0, hits);
      if (hits.report.robot) return;
    }
    if (checked[0] || checked[1]) {
      pairs_check(cross, margin, hits);
      if (hits.report.robot) return;
    }
    for (int arm = 0; arm < 2; ++arm) {
      const int other = 1 - arm;
      if (!checked[arm]) continue;
      // What this arm holds against the robot (other arm included) and what the other arm holds.
      if (with_held)
        for (ObjectId id : held[arm]) {
          int link = -1;
          if (held_vs_robot(id, arm, margin, link)) {
            hits.robot(-1, link);
            return;
          }
          for (ObjectId o : held[other])
            if (bodies_within(objects[id].body, objects[o].body, margin)) {
              hits.robot(-1, -1);
              return;
            }
        }
      // This arm against what the unchecked other arm holds (a checked other arm handles its own).
      if (!checked[other])
        for (ObjectId o : held[other])
          for (int index : arm_entries[arm])
            if (bodies_within(links[index].body, objects[o].body, margin)) {
              hits.robot(links[index].link, -1);
              return;
            }
    }
  }

  CollisionReport check_object(ObjectId id, QueryMode mode, bool with_robot) const {
    const ObjectEntry& o = object(id);
    Hits hits{mode, {}};
    for (size_t k = 0; k < env_ids.size(); ++k) {
      if (env_ids[k] == id || !env_boxes[k].overlaps(o.body.box)) continue;
      const ObjectEntry& other = objects[env_ids[k]];
      if (bodies_collide(o.body, other.body)) {
        hits.object(env_ids[k], other.kind);
        if (hits.done()) return hits.finish();
      }
    }
    for (int arm = 0; arm < 2; ++arm)
      for (ObjectId h : held[arm]) {
        if (h == id) continue;
        if (bodies_collide(o.body, objects[h].body)) {
          hits.object(h, objects[h].kind);
          if (hits.done()) return hits.finish();
        }
      }
    if (with_robot) {
      int link = -1;
      if (held_vs_robot(id, o.holder, 0.0, link)) hits.robot(-1, link);
    }
    return hits.finish();
  }

  // Distance over the pairs RobotQuery::margin applies to: the checked parts against obstacles, free objects
  // and the other arm (with what it holds).
  double min_distance(const RobotQuery& q, double best) const {
    const bool checked[2] = {q.arm[0], q.arm[1]};
    auto vs_env = [&](const Body& mine) {
      if (q.environment)
        for (ObjectId id : env_ids) best = bodies_distance(mine, objects[id].body, best);
    };
    for (int arm = 0; arm < 2; ++arm) {
      if (!checked[arm]) continue;
      const int other = 1 - arm;
      for (int index : arm_entries[arm]) {
        vs_env(links[index].body);
        if (q.robot && !checked[other])
          for (ObjectId o : held[other]) best = bodies_distance(links[index].body, objects[o].body, best);
      }
      if (q.held)
        for (ObjectId id : held[arm]) {
          vs_env(objects[id].body);
          if (!q.robot) continue;
          for (const LinkEntry& e : links)
            if (e.arm == other) best = bodies_distance(objects[id].body, e.body, best);
          for (ObjectId o : held[other]) best = bodies_distance(objects[id].body, objects[o].body, best);
        }
    }
    if (q.robot && (checked[0] || checked[1]))
      for (const auto& [a, b] : cross) best = bodies_distance(links[a].body, links[b].body, best);
    return std::max(0.0, best);
  }
};

CollisionWorld::CollisionWorld(const geometry::RobotModel& model, CollisionWorldOptions options)
    : impl_(std::make_unique<Impl>(model, std::move(options))) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;
CollisionWorld::CollisionWorld(const CollisionWorld& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
CollisionWorld& CollisionWorld::operator=(const CollisionWorld& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

const geometry::RobotModel& CollisionWorld::model() const { return *impl_->model; }
const AllowedCollisions& CollisionWorld::allowed_collisions() const { return *impl_->allowed; }

void CollisionWorld::set_robot_state(const geometry::RobotState& state) {
  // Per-arm FK (ArmKinematics) is several times cheaper than whole-robot link_poses, and the body is fixed.
  for (int arm = 0; arm < 2; ++arm) impl_->set_arm(arm, state.arm[arm], state.gripper[arm]);
}

void CollisionWorld::set_arm(Arm arm, const ArmConfig& q, double gripper_opening) {
  impl_->set_arm(geometry::arm_index(arm), q, gripper_opening);
}

void CollisionWorld::set_arm(Arm arm, const ArmConfig& q) {
  impl_->set_arm(geometry::arm_index(arm), q, impl_->state.gripper[geometry::arm_index(arm)]);
}

const geometry::RobotState& CollisionWorld::robot_state() const { return impl_->state; }
Pose CollisionWorld::tcp_pose(Arm arm) const { return impl_->tcp(geometry::arm_index(arm)); }

ObjectId CollisionWorld::add_object(const std::string& name, ObjectKind kind,
                                    const std::vector<geometry::PlacedShape>& shapes, const Pose& world_T_object) {
  if (name.empty()) throw InputError("collision object without a name");
  if (shapes.empty()) throw InputError("collision object '" + name + "' has no shapes");
  if (impl_->by_name.count(name)) throw InputError("duplicate collision object name '" + name + "'");
  ObjectId id;
  if (!impl_->free_ids.empty()) {
    id = impl_->free_ids.back();
    impl_->free_ids.pop_back();
  } else {
    id = static_cast<ObjectId>(impl_->objects.size());
    impl_->objects.emplace_back();
  }
  ObjectEntry& o = impl_->objects[id];
  o = ObjectEntry{};
  o.live = true;
  o.name = name;
  o.kind = kind;
  o.pose = world_T_object;
  o.body = make_body(shapes, kind == ObjectKind::Movable ? -impl_->options.object_shrink : 0.0);
  o.body.place(world_T_object);
  if (kind == ObjectKind::Movable && impl_->options.robot_clearance > 0)
    o.robot_body = make_body(shapes, impl_->options.robot_clearance - impl_->options.object_shrink);
  impl_->by_name.emplace(name, id);
  impl_->env_insert(id);
  return id;
}

void CollisionWorld::remove_object(ObjectId id) {
  ObjectEntry& o = impl_->object(id);
  if (o.holder >= 0)
    impl_->release(id);
  else
    impl_->env_erase(id);
  impl_->by_name.erase(o.name);
  o = ObjectEntry{};
  impl_->free_ids.push_back(id);
}

void CollisionWorld::set_object_pose(ObjectId id, const Pose& world_T_object) {
  ObjectEntry& o = impl_->object(id);
  o.pose = world_T_object;
  o.body.place(world_T_object);
  if (o.holder >= 0) {
    o.tcp_T_object = impl_->tcp(o.holder).inverse() * world_T_object;
  } else {
    if (!o.robot_body.shapes.empty()) o.robot_body.place(world_T_object);
    impl_->env_boxes[o.env_slot] = o.body.box;
  }
}

Pose CollisionWorld::object_pose(ObjectId id) const { return impl_->object(id).pose; }

bool CollisionWorld::contains(ObjectId id) const {
  return id >= 0 && id < static_cast<int>(impl_->objects.size()) && impl_->objects[id].live;
}

ObjectId CollisionWorld::find_object(std::string_view name) const {
  auto it = impl_->by_name.find(std::string(name));
  return it == impl_->by_name.end() ? kNoObject : it->second;
}

const std::string& CollisionWorld::object_name(ObjectId id) const { return impl_->object(id).name; }
ObjectKind CollisionWorld::object_kind(ObjectId id) const { return impl_->object(id).kind; }

std::vector<ObjectId> CollisionWorld::objects() const {
  std::vector<ObjectId> out;
  for (size_t i = 0; i < impl_->objects.size(); ++i)
    if (impl_->objects[i].live) out.push_back(static_cast<ObjectId>(i));
  return out;
}

int CollisionWorld::object_count() const { return static_cast<int>(impl_->by_name.size()); }

void CollisionWorld::attach(ObjectId id, Arm arm) {
  attach(id, arm, tcp_pose(arm).inverse() * impl_->object(id).pose);
}

void CollisionWorld::attach(ObjectId id, Arm arm, const Pose& tcp_T_object) {
  ObjectEntry& o = impl_->object(id);
  if (o.kind != ObjectKind::Movable)
    throw std::invalid_argument("CollisionWorld: cannot attach obstacle '" + o.name + "'");
  if (o.holder >= 0)
    impl_->release(id);
  else
    impl_->env_erase(id);
  const int a = geometry::arm_index(arm);
  o.holder = a;
  o.tcp_T_object = tcp_T_object;
  impl_->held[a].push_back(id);
  o.pose = impl_->tcp(a) * tcp_T_object;
  o.body.place(o.pose);
}

void CollisionWorld::detach(ObjectId id) {
  ObjectEntry& o = impl_->object(id);
  if (o.holder < 0) return;
  impl_->release(id);
  impl_->env_insert(id);
}

std::optional<Arm> CollisionWorld::holder(ObjectId id) const {
  const ObjectEntry& o = impl_->object(id);
  if (o.holder < 0) return std::nullopt;
  return static_cast<Arm>(o.holder);
}

std::vector<ObjectId> CollisionWorld::held_objects(Arm arm) const { return impl_->held[geometry::arm_index(arm)]; }

CollisionReport CollisionWorld::check_robot(const RobotQuery& query) const { return impl_->check_robot(query); }

CollisionReport CollisionWorld::check_arm(Arm arm, QueryMode mode, bool with_held, double margin) const {
  RobotQuery q = RobotQuery::only_arm(arm, mode);
  q.held = with_held;
  q.margin = margin;
  return impl_->check_robot(q);
}

CollisionReport CollisionWorld::check_object(ObjectId id, QueryMode mode, bool with_robot) const {
  return impl_->check_object(id, mode, with_robot);
}

CollisionReport CollisionWorld::check_object_at(ObjectId id, const Pose& world_T_object, QueryMode mode,
                                                bool with_robot) {
  ObjectEntry& o = impl_->object(id);
  // Move it, ask, move it back: O(its shapes), and exactly the state a real move would check.
  const Pose saved_pose = o.pose, saved_grasp = o.tcp_T_object;
  set_object_pose(id, world_T_object);
  CollisionReport report = impl_->check_object(id, mode, with_robot);
  set_object_pose(id, saved_pose);
  o.tcp_T_object = saved_grasp;
  return report;
}

double CollisionWorld::min_distance(const RobotQuery& query, double max_distance) const {
  return impl_->min_distance(query, max_distance);
}

std::vector<Aabb> CollisionWorld::arm_link_boxes(Arm arm) const {
  std::vector<Aabb> out;
  for (int index : impl_->arm_entries[geometry::arm_index(arm)]) out.push_back(impl_->links[index].body.box);
  return out;
}

std::vector<std::string> CollisionWorld::names(const CollisionReport& report) const {
  std::vector<std::string> out;
  for (ObjectId id : report.movable) out.push_back(object_name(id));
  for (ObjectId id : report.obstacles) out.push_back(object_name(id));
  return out;
}

std::string CollisionWorld::describe(const CollisionReport& report) const {
  if (!report.collision) return "free";
  auto list = [&](const std::vector<ObjectId>& ids) {
    std::string s;
    for (ObjectId id : ids) s += (s.empty() ? "" : ", ") + object_name(id);
    return s;
  };
  auto link_name = [&](int link) { return link < 0 ? std::string("held object") : impl_->model->links()[link].name; };
  std::string out;
  if (!report.movable.empty()) out += "movable: " + list(report.movable);
  if (!report.obstacles.empty()) out += (out.empty() ? "" : "; ") + std::string("obstacles: ") + list(report.obstacles);
  if (report.robot)
    out += (out.empty() ? "" : "; ") + std::string("robot: ") + link_name(report.robot_link_a) + " - " +
           link_name(report.robot_link_b);
  return out;
}

std::vector<std::pair<int, int>> CollisionWorld::robot_contacts() const {
  const Impl& m = *impl_;
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < m.links.size(); ++i)
    for (size_t j = i + 1; j < m.links.size(); ++j) {
      const LinkEntry &a = m.links[i], &b = m.links[j];
      if (a.arm < 0 && b.arm < 0) continue;  // the body never moves against itself
      if (m.allowed->allowed(a.link, b.link)) continue;
      if (bodies_collide(a.body, b.body)) out.emplace_back(std::min(a.link, b.link), std::max(a.link, b.link));
    }
  return out;
}

}  // namespace htamp::collision
