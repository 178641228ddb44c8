#include "reasoning/manipulation.h"

#include "reasoning/tcp_line.h"

namespace htamp::reasoning {

PlaceMotion place_motion(const geometry::IkSolver& ik, scene::CollisionScene& scene, const scene::MovableObject& object,
                         const Pose& world_T_place, const scene::Grasp& grasp, const MotionParams& params,
                         const ArmConfig& preferred, uint64_t seed, bool slide_in) {
  const Arm arm = ik.kinematics().arm();
  const geometry::RobotState saved_robot = scene.world.robot_state();
  const collision::ObjectId id = scene.id(object.name);
  const Pose saved_pose = scene.world.object_pose(id);
  const Pose place_tcp = world_T_place * grasp.object_T_tcp;
  Pose above_tcp = place_tcp;
  above_tcp.translation().z() += params.lift;
  if (slide_in && grasp.kind != scene::Grasp::Kind::Top) {
    const Eigen::Vector3d approach = world_T_place.linear() * grasp.approach();
    above_tcp.translation() = place_tcp.translation() - params.lift * approach + Eigen::Vector3d(0, 0, 0.004);
  }

  PlaceMotion m;
  geometry::IkRequest req;
  req.target = above_tcp;
  req.preferred = preferred;
  req.max_solutions = params.ik_postures;
  req.max_attempts = params.ik_attempts;
  req.seed = seed;
  const geometry::IkResult above = ik.solve(req);
  for (const ArmConfig& q : above.solutions) {
    PlaceMotion c;
    c.above = q;
    // Descend with the object held (it moves with the hand).
    scene.world.set_object_pose(id, world_T_place);
    scene.world.set_arm(arm, q, 0.5 * grasp.width);
    {
      // Attach at the grasp: the object's pose relative to the TCP.
      scene.world.attach(id, arm, grasp.object_T_tcp.inverse());
    }
    c.contacts = arm_contacts(scene, arm, q, 0.5 * grasp.width, true, "");
    TcpLineRequest d;
    d.arm = arm;
    d.start = q;
    d.from = above_tcp;
    d.to = place_tcp;
    d.step = params.step;
    d.opening = 0.5 * grasp.width;
    d.with_held = true;
    d.seed = seed + 300;
    TcpLine descend = tcp_line(ik, scene, d);
    scene.world.detach(id);
    scene.world.set_object_pose(id, world_T_place);
    c.contacts.merge(descend.contacts);
    if (descend.kinematic && !c.contacts.hard) {
      // Release and back off along the approach, fingers open, the object standing at the placement.
      TcpLineRequest r = d;
      r.start = descend.path.back();
      r.from = place_tcp;
      r.to = world_T_place * grasp.object_T_pregrasp();
      r.opening = release_opening(grasp, params);
      r.with_held = false;
      r.ignore = object.name;
      r.seed = seed + 400;
      TcpLine retreat = tcp_line(ik, scene, r);
      c.contacts.merge(retreat.contacts);
      c.kinematic = retreat.kinematic;
      c.retreat = std::move(retreat.path);
    }
    c.descend = std::move(descend.path);
    const bool c_usable = c.kinematic && !c.contacts.hard;
    const bool m_usable = m.kinematic && !m.contacts.hard;
    if (m.descend.empty() || (c_usable && !m_usable) ||
        (c_usable == m_usable && c.contacts.movable.size() < m.contacts.movable.size()))
      m = std::move(c);
    if (m.free()) break;
  }
  scene.world.set_object_pose(id, saved_pose);
  scene.world.set_robot_state(saved_robot);
  return m;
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
      out.hard = false;
      return out;
    }
    if (p.contacts.hard || q.contacts.hard) continue;
    std::set<std::string> b = p.contacts.movable;
    b.insert(q.contacts.movable.begin(), q.contacts.movable.end());
    if (!have_best || b.size() < out.blockers.size()) {
      out.blockers = std::move(b);
      out.grasp = g;
      out.hard = false;
      have_best = true;
    }
  }
  return out;
}

}  // namespace htamp::reasoning
