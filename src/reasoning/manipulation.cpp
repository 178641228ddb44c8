#include "reasoning/manipulation.h"

#include "reasoning/tcp_line.h"

namespace htamp::reasoning {

namespace {

// The place's TCP poses: above (or, sliding in, in front of) the placement, and at it.
std::pair<Pose, Pose> place_tcps(const Pose& world_T_place, const scene::Grasp& grasp, const MotionParams& params,
                                 bool slide_in) {
  const Pose place_tcp = world_T_place * grasp.object_T_tcp;
  Pose above_tcp = place_tcp;
  above_tcp.translation().z() += params.lift;
  if (slide_in && grasp.kind != scene::Grasp::Kind::Top) {
    const Eigen::Vector3d approach = world_T_place.linear() * grasp.approach();
    above_tcp.translation() = place_tcp.translation() - params.lift * approach + Eigen::Vector3d(0, 0, 0.004);
  }
  return {above_tcp, place_tcp};
}

TcpLineRequest descend_request(Arm arm, const ArmConfig& above, const Pose& above_tcp, const Pose& place_tcp,
                               const scene::Grasp& grasp, const MotionParams& params, uint64_t seed) {
  TcpLineRequest d;
  d.arm = arm;
  d.start = above;
  d.from = above_tcp;
  d.to = place_tcp;
  d.step = params.step;
  d.opening = 0.5 * grasp.width;
  d.with_held = true;
  d.seed = seed + 300;
  return d;
}

TcpLineRequest retreat_request(const TcpLineRequest& d, const ArmConfig& placed, const Pose& world_T_place,
                               const scene::MovableObject& object, const scene::Grasp& grasp,
                               const MotionParams& params, uint64_t seed) {
  TcpLineRequest r = d;
  r.start = placed;
  r.from = d.to;
  r.to = world_T_place * grasp.object_T_pregrasp();
  r.opening = release_opening(grasp, params);
  r.with_held = false;
  r.ignore = object.name;
  r.seed = seed + 400;
  return r;
}

bool place_better(const PlaceMotion& c, const PlaceMotion& m) {
  const bool c_usable = c.kinematic && !c.contacts.hard;
  const bool m_usable = m.kinematic && !m.contacts.hard;
  return m.descend.empty() || (c_usable && !m_usable) ||
         (c_usable == m_usable && c.contacts.movable.size() < m.contacts.movable.size());
}

}  // namespace

PlaceSkeleton place_skeleton(const geometry::IkSolver& ik, scene::CollisionScene& scene,
                             const scene::MovableObject& object, const Pose& world_T_place, const scene::Grasp& grasp,
                             const MotionParams& params, const ArmConfig& preferred, uint64_t seed, bool slide_in) {
  const Arm arm = ik.kinematics().arm();
  const geometry::RobotState saved = scene.world.robot_state();
  const auto [above_tcp, place_tcp] = place_tcps(world_T_place, grasp, params, slide_in);
  geometry::IkRequest req;
  req.target = above_tcp;
  req.preferred = preferred;
  req.max_solutions = params.ik_postures;
  req.max_attempts = params.ik_attempts;
  req.seed = seed;
  PlaceSkeleton out;
  out.slide_in = slide_in;
  for (const ArmConfig& q : ik.solve(req).solutions) {
    PlacePosture p;
    const TcpLineRequest d = descend_request(arm, q, above_tcp, place_tcp, grasp, params, seed);
    p.descend = tcp_chain(ik, d);
    if (p.descend.kinematic)
      p.retreat = tcp_chain(ik, retreat_request(d, p.descend.path.back(), world_T_place, object, grasp, params, seed));
    add_line_boxes(scene, arm, p.descend.path, 0.5 * grasp.width, params.sweep_margin, out.sweep);
    add_line_boxes(scene, arm, p.retreat.path, release_opening(grasp, params), params.sweep_margin, out.sweep);
    out.postures.push_back(std::move(p));
  }
  if (!out.postures.empty()) {
    // The object itself on its way down (or in).
    add_object_sweep(object, world_T_place, above_tcp.translation() - place_tcp.translation(), params.sweep_margin,
                     out.sweep);
  }
  scene.world.set_robot_state(saved);
  return out;
}

PlaceMotion place_contacts(const PlaceSkeleton& skeleton, Arm arm, scene::CollisionScene& scene,
                           const scene::MovableObject& object, const Pose& world_T_place, const scene::Grasp& grasp,
                           const MotionParams& params) {
  const geometry::RobotState saved_robot = scene.world.robot_state();
  const collision::ObjectId id = scene.id(object.name);
  const Pose saved_pose = scene.world.object_pose(id);
  const auto [above_tcp, place_tcp] = place_tcps(world_T_place, grasp, params, skeleton.slide_in);
  PlaceMotion m;
  for (const PlacePosture& p : skeleton.postures) {
    PlaceMotion c;
    c.above = p.descend.path.front();
    // Descend with the object held (attached at the grasp: it moves with the hand).
    scene.world.set_object_pose(id, world_T_place);
    scene.world.set_arm(arm, c.above, 0.5 * grasp.width);
    scene.world.attach(id, arm, grasp.object_T_tcp.inverse());
    c.contacts = arm_contacts(scene, arm, c.above, 0.5 * grasp.width, true, "");
    const TcpLineRequest d = descend_request(arm, c.above, above_tcp, place_tcp, grasp, params, 0);
    c.contacts.merge(line_contacts(scene, d, p.descend.path));
    scene.world.detach(id);
    scene.world.set_object_pose(id, world_T_place);
    if (p.descend.kinematic && !c.contacts.hard) {
      // Release and back off along the approach, fingers open, the object standing at the placement.
      c.contacts.merge(line_contacts(scene, retreat_request(d, p.descend.path.back(), world_T_place, object, grasp, params, 0),
                                     p.retreat.path));
      c.kinematic = p.retreat.kinematic;
      c.retreat = p.retreat.path;
    }
    c.descend = p.descend.path;
    if (place_better(c, m)) m = std::move(c);
    if (m.free()) break;
  }
  scene.world.set_object_pose(id, saved_pose);
  scene.world.set_robot_state(saved_robot);
  return m;
}

PlaceMotion place_motion(const geometry::IkSolver& ik, scene::CollisionScene& scene, const scene::MovableObject& object,
                         const Pose& world_T_place, const scene::Grasp& grasp, const MotionParams& params,
                         const ArmConfig& preferred, uint64_t seed, bool slide_in) {
  const PlaceSkeleton s = place_skeleton(ik, scene, object, world_T_place, grasp, params, preferred, seed, slide_in);
  return place_contacts(s, ik.kinematics().arm(), scene, object, world_T_place, grasp, params);
}

TransferChoice choose_transfer_grasp(const std::vector<int>& candidates,
                                     const std::function<const PickMotion&(int)>& pick,
                                     const std::function<const PlaceMotion&(int)>& place) {
  TransferChoice out;
  out.hard = true;
  bool have_best = false;
  for (int g : candidates) {
    const PickMotion& p = pick(g);
    if (!p.kinematic) continue;
    const PlaceMotion& q = place(g);
    if (!q.kinematic) continue;
    out.kinematic = true;
    if (p.free() && q.free()) {
      out.ok = true;
      out.grasp = g;
      out.blockers.clear();
      out.pick_blockers.clear();
      out.hard = false;
      return out;
    }
    if (p.contacts.hard || q.contacts.hard) continue;
    std::set<std::string> b = p.contacts.movable;
    b.insert(q.contacts.movable.begin(), q.contacts.movable.end());
    if (!have_best || b.size() < out.blockers.size()) {
      out.blockers = std::move(b);
      out.pick_blockers = p.contacts.movable;
      out.grasp = g;
      out.hard = false;
      have_best = true;
    }
  }
  return out;
}

}  // namespace htamp::reasoning
