// Manipulation reasoning (R_mnp, paper section 5): the grasp an object is carried with must work both where
// it is picked and where it is put down. For one grasp and a placement: IK above the placement, the
// straight descent with the object in the hand, the release and the straight retreat, each waypoint
// collision-checked. choose_transfer_grasp() is the paper's loop over grasps.
#pragma once

#include <functional>
#include <vector>

#include "reasoning/reachability.h"

namespace htamp::reasoning {

// The geometric details of putting one object down with one grasp.
struct PlaceMotion {
  bool kinematic = false;
  ArmConfig above = ArmConfig::Zero();  // TCP params.lift above the placement, object in the hand
  std::vector<ArmConfig> descend;       // above .. placed (object held)
  std::vector<ArmConfig> retreat;       // placed .. backed off along the approach (fingers open)
  Contacts contacts;

  bool free() const { return kinematic && contacts.free(); }
};

// As for picks: the IK part of a place (postures above the placement, the descent and the retreat as IK
// chains), which no other movable object changes, and what it touches in the scene's world.
struct PlacePosture {
  TcpLine descend;  // above .. placed
  TcpLine retreat;  // placed .. backed off (computed when descend is kinematic)
};
struct PlaceSkeleton {
  std::vector<PlacePosture> postures;
  bool slide_in = false;
  Sweep sweep;  // as PickSkeleton::sweep
};
PlaceSkeleton place_skeleton(const geometry::IkSolver& ik, scene::CollisionScene& scene,
                             const scene::MovableObject& object, const Pose& world_T_place, const scene::Grasp& grasp,
                             const MotionParams& params, const ArmConfig& preferred, uint64_t seed, bool slide_in);
PlaceMotion place_contacts(const PlaceSkeleton& skeleton, Arm arm, scene::CollisionScene& scene,
                           const scene::MovableObject& object, const Pose& world_T_place, const scene::Grasp& grasp,
                           const MotionParams& params);

// The scene holds the query's world; the object itself is moved to the placement for the query (and put
// back). `preferred`: the posture IK starts from (e.g. the end of the lift). `slide_in` (a placement under a
// ceiling, reasoning/shelf_entry.h): a side grasp comes in horizontally along its approach, `lift` back
// and 4 mm up, instead of from `lift` above.
PlaceMotion place_motion(const geometry::IkSolver& ik, scene::CollisionScene& scene, const scene::MovableObject& object,
                         const Pose& world_T_place, const scene::Grasp& grasp, const MotionParams& params,
                         const ArmConfig& preferred, uint64_t seed, bool slide_in = false);

struct TransferChoice {
  bool ok = false;
  int grasp = -1;                  // index into the object's grasps
  bool kinematic = false;          // some grasp worked kinematically at both ends
  std::set<std::string> blockers;  // movable objects in the way of the least blocked grasp
  std::set<std::string> pick_blockers;  // of them, those in the way at the pick
  bool hard = false;               // every kinematic grasp touches an obstacle or the robot
};

// Over the candidate grasps in order: the first whose pick (pick(i)) and place (place(i)) are both free.
// The callbacks are the (cached) single-grasp queries.
TransferChoice choose_transfer_grasp(const std::vector<int>& candidates,
                                     const std::function<const PickMotion&(int)>& pick,
                                     const std::function<const PlaceMotion&(int)>& place);

}  // namespace htamp::reasoning
