// Reachability reasoning (R_rch, paper section 5): can the arm get to a grasp of an object where it stands,
// collision-free? For one grasp: IK for the pre-grasp pose, the straight approach to the grasp and the
// lift with the object in the hand, each waypoint collision-checked; what they touch is reported, movable
// objects separately (the critical objects of isCrit).
#pragma once

#include <cstdint>
#include <vector>

#include "collision/aabb.h"
#include "geometry/ik.h"
#include "reasoning/contacts.h"
#include "reasoning/tcp_line.h"
#include "scene/grasps.h"

namespace htamp::reasoning {

struct MotionParams {
  double step = 0.01;     // m between waypoints of straight TCP lines
  double lift = 0.06;     // m the object is raised after the grasp (and lowered before a release)
  // Restarts for the grasp / pre-place IK. In clutter 43 % of the grasp IK calls find no posture and spend
  // them all: 40 made clutter-40 planning 30 % slower without more plans holding (docs/tamp.md).
  int ik_attempts = 24;
  int ik_postures = 2;    // distinct IK postures tried per pose
  int max_grasps = 20;    // grasps considered per object (the paper's 20 pre-grasp poses)
  // Every straight line (approach, lift, descent, retreat) and every grasp or place posture keeps the
  // robot this far (m, less object_shrink: 3 mm) from movable objects other than the one handled
  // (CollisionWorldOptions::robot_clearance). A hand that grazed a neighbour within the former 5 mm
  // object shrink tipped it in physics.
  double clearance = 0.004;
  // Movable objects shrink by this much in the reasoning scene so that touching pairs (an object on the
  // table, two objects side by side) do not count as collisions.
  double object_shrink = 0.001;
  // Objects farther than this (m, in x-y) from the object a pick or place query is about do not enter
  // its cache key: moving them does not invalidate the answer.
  double locality_radius = 0.35;
  // Pick answers depend on the movable objects whose boxes come within this (m) of a pick skeleton's
  // swept link boxes (PickSkeleton::sweep).
  double sweep_margin = 0.01;
  double finger_slack = 0.002;  // m per finger beyond half the object's width while approaching
  // m per finger beyond half the object's width when letting go: a friction grasp holds the object a few
  // millimetres off the hand's centre, and a finger still touching it drags it along the retreat.
  double release_slack = 0.006;
};

// The per-finger opening the hand approaches (and leaves) an object with: half its width plus the slack,
// at most the grasp's own opening.
double approach_opening(const scene::Grasp& grasp, const MotionParams& params);
// The per-finger opening a placed object is released with (and the hand retreats with): half its width
// plus release_slack, at most the finger stroke.
double release_opening(const scene::Grasp& grasp, const MotionParams& params);

// The geometric details of picking one object with one grasp.
struct PickMotion {
  bool kinematic = false;          // IK found the pre-grasp and followed approach and lift
  ArmConfig pregrasp = ArmConfig::Zero();
  std::vector<ArmConfig> approach; // pregrasp .. grasp (fingers open)
  std::vector<ArmConfig> lift;     // grasp .. lifted (object held)
  Contacts contacts;               // of the best posture found

  bool free() const { return kinematic && contacts.free(); }
};

// The part of a pick no movable object changes: the IK postures at the grasp (those touching no obstacle
// and not the robot, the other arm as the scene has it) and from each the approach, backwards from the
// grasp to the pre-grasp, and the lift as IK chains. pick_motion() is pick_skeleton() and then
// pick_contacts(), what the skeleton's postures touch in the scene's world.
struct PickPosture {
  ArmConfig at_grasp = ArmConfig::Zero();
  TcpLine back_out;  // grasp .. pre-grasp
  TcpLine lift;      // grasp .. lifted (computed when back_out is kinematic)
};
// Boxes swept by a motion, with their union: most objects of a table are told apart by that one test.
struct Sweep {
  std::vector<collision::Aabb> boxes;
  collision::Aabb bound;

  void add(const collision::Aabb& b) {
    boxes.push_back(b);
    bound.merge(b);
  }
  bool meets(const collision::Aabb& box) const {
    if (!bound.overlaps(box)) return false;
    for (const collision::Aabb& b : boxes)
      if (b.overlaps(box)) return true;
    return false;
  }
};
struct PickSkeleton {
  std::vector<PickPosture> postures;
  // Where the postures' arm (per link, per line) and the lifted object go, grown by the sweep margin: only
  // movable objects whose boxes meet one of these can touch them (Reasoner::pick keys its answers by them).
  Sweep sweep;
};
// The boxes of the arm's links at every waypoint of a line, merged per link and grown by `margin`, into
// `sweep` (the scene's arm is moved).
void add_line_boxes(scene::CollisionScene& scene, Arm arm, const std::vector<ArmConfig>& path, double opening,
                    double margin, Sweep& sweep);
// The world box of a movable object standing at world_T_object (full size).
collision::Aabb object_box(const scene::MovableObject& object, const Pose& world_T_object);
// The box of the object moved straight by `shift` from world_T_object (lifted, lowered), grown by margin.
void add_object_sweep(const scene::MovableObject& object, const Pose& world_T_object, const Eigen::Vector3d& shift,
                      double margin, Sweep& sweep);
PickSkeleton pick_skeleton(const geometry::IkSolver& ik, scene::CollisionScene& scene, const scene::MovableObject& object,
                           const Pose& world_T_object, const scene::Grasp& grasp, const MotionParams& params,
                           uint64_t seed);
PickMotion pick_contacts(const PickSkeleton& skeleton, Arm arm, scene::CollisionScene& scene,
                         const scene::MovableObject& object, const Pose& world_T_object, const scene::Grasp& grasp,
                         const MotionParams& params);

// The scene must hold the world of the query (apply_world); the object is `object` at world_T_object in it.
// The scene's objects and the arm are left as they were.
PickMotion pick_motion(const geometry::IkSolver& ik, scene::CollisionScene& scene, const scene::MovableObject& object,
                       const Pose& world_T_object, const scene::Grasp& grasp, const MotionParams& params, uint64_t seed);

// The shoulder (joint 2) of each arm in world x-y, roughly (body frame + 0.1 m in z).
Eigen::Vector2d shoulder_xy(Arm arm);

// The grasps worth trying for `arm` on an object at world_T_object, most natural first: those whose
// approach points away from the arm's shoulder (the hand comes from the robot's side), at most max_grasps.
// Indices into `grasps`.
std::vector<int> candidate_grasps(Arm arm, const Pose& world_T_object, const std::vector<scene::Grasp>& grasps,
                                  int max_grasps);

}  // namespace htamp::reasoning
