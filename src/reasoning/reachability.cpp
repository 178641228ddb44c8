#include "reasoning/reachability.h"

#include <algorithm>
#include <cmath>

#include "geometry/yumi_constants.h"
#include "reasoning/tcp_line.h"

namespace htamp::reasoning {

namespace {

// Runs the approach (backwards, from the grasp posture out to the pre-grasp) and the lift from one grasp
// posture.
PickMotion from_posture(const geometry::IkSolver& ik, scene::CollisionScene& scene, const scene::MovableObject& object,
                        const Pose& world_T_object, const scene::Grasp& grasp, const MotionParams& params,
                        const ArmConfig& at_grasp, uint64_t seed) {
  const Arm arm = ik.kinematics().arm();
  PickMotion m;
  m.contacts = arm_contacts(scene, arm, at_grasp, approach_opening(grasp, params), false, object.name);
  if (m.contacts.hard) return m;
  const Pose grasp_tcp = world_T_object * grasp.object_T_tcp;
  const Pose pre_tcp = world_T_object * grasp.object_T_pregrasp();
  TcpLineRequest a;
  a.arm = arm;
  a.start = at_grasp;
  a.from = grasp_tcp;
  a.to = pre_tcp;
  a.step = params.step;
  a.opening = approach_opening(grasp, params);
  a.ignore = object.name;
  a.seed = seed + 100;
  TcpLine back_out = tcp_line(ik, scene, a);
  m.contacts.merge(back_out.contacts);
  if (!back_out.kinematic || m.contacts.hard) return m;
  m.approach.assign(back_out.path.rbegin(), back_out.path.rend());
  m.pregrasp = m.approach.front();

  // Lift with the object in the closed hand.
  const collision::ObjectId id = scene.id(object.name);
  const Pose saved = scene.world.object_pose(id);
  scene.world.set_object_pose(id, world_T_object);
  scene.world.set_arm(arm, at_grasp, 0.5 * grasp.width);
  scene.world.attach(id, arm, grasp.object_T_tcp.inverse());
  TcpLineRequest l = a;
  l.from = grasp_tcp;
  l.to = grasp_tcp;
  l.to.translation().z() += params.lift;
  l.opening = 0.5 * grasp.width;
  l.with_held = true;
  l.ignore.clear();
  l.seed = seed + 200;
  TcpLine lift = tcp_line(ik, scene, l);
  scene.world.detach(id);
  scene.world.set_object_pose(id, saved);
  m.contacts.merge(lift.contacts);
  m.lift = std::move(lift.path);
  m.kinematic = lift.kinematic;
  return m;
}

// Fewer movable contacts is better; hard contacts or kinematic failure are worst.
bool better(const PickMotion& a, const PickMotion& b) {
  const bool ua = a.kinematic && !a.contacts.hard, ub = b.kinematic && !b.contacts.hard;
  if (ua != ub) return ua;
  return a.contacts.movable.size() < b.contacts.movable.size();
}

}  // namespace

double approach_opening(const scene::Grasp& grasp, const MotionParams& params) {
  return std::min(grasp.opening, 0.5 * grasp.width + params.finger_slack);
}

double release_opening(const scene::Grasp& grasp, const MotionParams& params) {
  return std::min(geometry::yumi::kFingerStroke, std::max(approach_opening(grasp, params), 0.5 * grasp.width + params.release_slack));
}

PickMotion pick_motion(const geometry::IkSolver& ik, scene::CollisionScene& scene, const scene::MovableObject& object,
                       const Pose& world_T_object, const scene::Grasp& grasp, const MotionParams& params,
                       uint64_t seed) {
  const Arm arm = ik.kinematics().arm();
  const geometry::RobotState saved = scene.world.robot_state();
  geometry::IkRequest req;
  req.target = world_T_object * grasp.object_T_tcp;
  req.preferred = home_config(arm);
  req.max_solutions = params.ik_postures;
  req.max_attempts = params.ik_attempts;
  req.seed = seed;
  // Postures that touch only movable objects (or nothing): the others can never be used.
  req.accept = [&](const ArmConfig& q) { return !arm_contacts(scene, arm, q, approach_opening(grasp, params), false, object.name).hard; };
  const geometry::IkResult pre = ik.solve(req);
  PickMotion best;
  for (const ArmConfig& q : pre.solutions) {
    PickMotion m = from_posture(ik, scene, object, world_T_object, grasp, params, q, seed);
    if (m.free()) {
      best = std::move(m);
      break;
    }
    if (best.approach.empty() || better(m, best)) best = std::move(m);
  }
  scene.world.set_robot_state(saved);
  return best;
}

Eigen::Vector2d shoulder_xy(Arm arm) { return Eigen::Vector2d(0.12, arm == Arm::Left ? 0.125 : -0.125); }

std::vector<int> candidate_grasps(Arm arm, const Pose& world_T_object, const std::vector<scene::Grasp>& grasps,
                                  int max_grasps) {
  const Eigen::Vector2d shoulder = shoulder_xy(arm);
  const Eigen::Vector2d to_object = (world_T_object.translation().head<2>() - shoulder).normalized();
  std::vector<std::pair<double, int>> scored;
  for (size_t i = 0; i < grasps.size(); ++i) {
    const Eigen::Vector3d a = world_T_object.linear() * grasps[i].approach();
    double score;
    if (grasps[i].kind == scene::Grasp::Kind::Top) {
      score = 0;  // straight down: always natural
    } else {
      const Eigen::Vector2d ah = a.head<2>().normalized();
      const double angle = std::acos(std::clamp(ah.dot(to_object), -1.0, 1.0));
      if (angle > 1.75) continue;  // the hand would come from behind the object
      score = angle;
    }
    scored.emplace_back(score, static_cast<int>(i));
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<int> out;
  for (const auto& [score, i] : scored) {
    if (static_cast<int>(out.size()) >= max_grasps) break;
    out.push_back(i);
  }
  return out;
}

}  // namespace htamp::reasoning
