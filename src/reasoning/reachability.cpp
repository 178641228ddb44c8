#include "reasoning/reachability.h"

#include <algorithm>
#include <cmath>

#include "geometry/yumi_constants.h"
#include "reasoning/tcp_line.h"
#include "scene/overlap.h"

namespace htamp::reasoning {

namespace {

// The approach (backwards, from the grasp posture out to the pre-grasp) and the lift from one grasp
// posture, as requests for their TCP lines.
TcpLineRequest back_out_request(Arm arm, const Pose& world_T_object, const scene::Grasp& grasp,
                                const MotionParams& params, const ArmConfig& at_grasp, const std::string& object,
                                uint64_t seed) {
  TcpLineRequest a;
  a.arm = arm;
  a.start = at_grasp;
  a.from = world_T_object * grasp.object_T_tcp;
  a.to = world_T_object * grasp.object_T_pregrasp();
  a.step = params.step;
  a.opening = approach_opening(grasp, params);
  a.ignore = object;
  a.seed = seed + 100;
  return a;
}

TcpLineRequest lift_request(const TcpLineRequest& back_out, const MotionParams& params, const scene::Grasp& grasp,
                            uint64_t seed) {
  TcpLineRequest l = back_out;
  l.to = back_out.from;
  l.to.translation().z() += params.lift;
  l.opening = 0.5 * grasp.width;
  l.with_held = true;
  l.ignore.clear();
  l.seed = seed + 200;
  return l;
}

// What one posture of the skeleton touches in the scene's world: at the grasp, along the approach, and
// lifting the object in the closed hand.
PickMotion from_posture(scene::CollisionScene& scene, const scene::MovableObject& object, const Pose& world_T_object,
                        const scene::Grasp& grasp, const MotionParams& params, const PickPosture& posture, Arm arm) {
  PickMotion m;
  m.contacts = arm_contacts(scene, arm, posture.at_grasp, approach_opening(grasp, params), false, object.name);
  if (m.contacts.hard) return m;
  const TcpLineRequest a = back_out_request(arm, world_T_object, grasp, params, posture.at_grasp, object.name, 0);
  m.contacts.merge(line_contacts(scene, a, posture.back_out.path));
  if (!posture.back_out.kinematic || m.contacts.hard) return m;
  m.approach.assign(posture.back_out.path.rbegin(), posture.back_out.path.rend());
  m.pregrasp = m.approach.front();

  const collision::ObjectId id = scene.id(object.name);
  const Pose saved = scene.world.object_pose(id);
  scene.world.set_object_pose(id, world_T_object);
  scene.world.set_arm(arm, posture.at_grasp, 0.5 * grasp.width);
  scene.world.attach(id, arm, grasp.object_T_tcp.inverse());
  m.contacts.merge(line_contacts(scene, lift_request(a, params, grasp, 0), posture.lift.path));
  scene.world.detach(id);
  scene.world.set_object_pose(id, saved);
  m.lift = posture.lift.path;
  m.kinematic = posture.lift.kinematic;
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

PickSkeleton pick_skeleton(const geometry::IkSolver& ik, scene::CollisionScene& scene, const scene::MovableObject& object,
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
  PickSkeleton out;
  for (const ArmConfig& q : pre.solutions) {
    PickPosture p;
    p.at_grasp = q;
    const TcpLineRequest a = back_out_request(arm, world_T_object, grasp, params, q, object.name, seed);
    p.back_out = tcp_chain(ik, a);
    if (p.back_out.kinematic) p.lift = tcp_chain(ik, lift_request(a, params, grasp, seed));
    add_line_boxes(scene, arm, p.back_out.path, approach_opening(grasp, params), params.sweep_margin, out.sweep);
    add_line_boxes(scene, arm, p.lift.path, 0.5 * grasp.width, params.sweep_margin, out.sweep);
    out.postures.push_back(std::move(p));
  }
  if (!out.postures.empty()) {
    // The object itself on its way up.
    add_object_sweep(object, world_T_object, Eigen::Vector3d(0, 0, params.lift), params.sweep_margin, out.sweep);
  }
  scene.world.set_robot_state(saved);
  return out;
}

PickMotion pick_contacts(const PickSkeleton& skeleton, Arm arm, scene::CollisionScene& scene,
                         const scene::MovableObject& object, const Pose& world_T_object, const scene::Grasp& grasp,
                         const MotionParams& params) {
  const geometry::RobotState saved = scene.world.robot_state();
  PickMotion best;
  for (const PickPosture& posture : skeleton.postures) {
    PickMotion m = from_posture(scene, object, world_T_object, grasp, params, posture, arm);
    if (m.free()) {
      best = std::move(m);
      break;
    }
    if (best.approach.empty() || better(m, best)) best = std::move(m);
  }
  scene.world.set_robot_state(saved);
  return best;
}

PickMotion pick_motion(const geometry::IkSolver& ik, scene::CollisionScene& scene, const scene::MovableObject& object,
                       const Pose& world_T_object, const scene::Grasp& grasp, const MotionParams& params,
                       uint64_t seed) {
  const PickSkeleton skeleton = pick_skeleton(ik, scene, object, world_T_object, grasp, params, seed);
  return pick_contacts(skeleton, ik.kinematics().arm(), scene, object, world_T_object, grasp, params);
}

collision::Aabb object_box(const scene::MovableObject& object, const Pose& world_T_object) {
  const scene::UprightSolid s = scene::solid_at(object, world_T_object);
  Eigen::Vector2d half;
  if (s.disc) {
    half = Eigen::Vector2d::Constant(s.radius);
  } else {
    const double c = std::abs(std::cos(s.yaw)), n = std::abs(std::sin(s.yaw));
    half = Eigen::Vector2d(c * s.half.x() + n * s.half.y(), n * s.half.x() + c * s.half.y());
  }
  collision::Aabb b;
  b.lo << s.center - half, s.z_min;
  b.hi << s.center + half, s.z_max;
  return b;
}

void add_object_sweep(const scene::MovableObject& object, const Pose& world_T_object, const Eigen::Vector3d& shift,
                      double margin, Sweep& sweep) {
  collision::Aabb b = object_box(object, world_T_object);
  Pose moved = world_T_object;
  moved.translation() += shift;
  b.merge(object_box(object, moved));
  b.lo.array() -= margin;
  b.hi.array() += margin;
  sweep.add(b);
}

void add_line_boxes(scene::CollisionScene& scene, Arm arm, const std::vector<ArmConfig>& path, double opening,
                    double margin, Sweep& sweep) {
  std::vector<collision::Aabb> per_link;
  for (const ArmConfig& q : path) {
    scene.world.set_arm(arm, q, opening);
    const std::vector<collision::Aabb> boxes = scene.world.arm_link_boxes(arm);
    if (per_link.empty()) per_link.resize(boxes.size());
    for (size_t k = 0; k < boxes.size(); ++k) per_link[k].merge(boxes[k]);
  }
  for (collision::Aabb& b : per_link) {
    if (b.empty()) continue;
    b.lo.array() -= margin;
    b.hi.array() += margin;
    sweep.add(b);
  }
}

Eigen::Vector2d shoulder_xy(Arm arm) { return Eigen::Vector2d(0.12, arm == Arm::Left ? 0.125 : -0.125); }

std::vector<int> candidate_grasps(Arm arm, const Pose& world_T_object, const std::vector<scene::Grasp>& grasps,
                                  int max_grasps) {
  constexpr double kFromBehind = 1.75;  // rad off the arm's bearing: a side approach beyond comes from behind
  const Eigen::Vector2d shoulder = shoulder_xy(arm);
  const Eigen::Vector2d to_object = (world_T_object.translation().head<2>() - shoulder).normalized();
  std::vector<std::pair<double, int>> scored;
  for (size_t i = 0; i < grasps.size(); ++i) {
    const Eigen::Vector3d a = world_T_object.linear() * grasps[i].approach();
    double score;
    if (grasps[i].kind == scene::Grasp::Kind::Top) {
      // Straight down: always natural; shifted across the fingers: above every side grasp kept (for tight
      // places beside a taller neighbour), so after every centred grasp.
      score = grasps[i].shift == 0 ? 0.0 : kFromBehind + 1.0;
    } else {
      const Eigen::Vector2d ah = a.head<2>().normalized();
      const double angle = std::acos(std::clamp(ah.dot(to_object), -1.0, 1.0));
      if (angle > kFromBehind) continue;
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
