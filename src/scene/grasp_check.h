// Reachability reasoning over a collision scene (the paper's R_rch, §5): for an object and an arm, which
// grasps have an IK solution at all, and which have a collision-free one; and the same for placing a held
// object. Numerical: "no solution" means none found in IkRequest::max_attempts seeded restarts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/ik.h"
#include "scene/collision_scene.h"
#include "scene/grasps.h"

namespace htamp::scene {

struct GraspReach {
  std::string grasp;
  bool kinematic = false;                 // an IK solution within joint limits exists (collisions ignored)
  bool collision_free = false;            // a solution whose arm touches nothing exists
  geometry::ArmConfig q = geometry::ArmConfig::Zero();  // the collision-free solution, else a kinematic one
  std::vector<std::string> blocking;      // kinematic but not collision-free: what the solutions touched
                                          // ("robot" for the robot itself)
};

struct ReachOptions {
  int max_attempts = 48;   // IK restarts per grasp and question
  uint64_t seed = 1;
};

// Grasping `object` (its world pose is taken from the collision scene), fingers at each grasp's opening;
// the other arm stays where the scene has it. The arm holds nothing.
std::vector<GraspReach> check_grasps(CollisionScene& scene, const geometry::IkSolver& ik, const MovableObject& object,
                                     const std::vector<Grasp>& grasps, const ReachOptions& options = {});

// Placing `object` at world_T_object while `ik`'s arm holds it with each grasp (fingers closed on its
// width): the held object is checked too. The object is moved there for the query and put back after.
std::vector<GraspReach> check_placements(CollisionScene& scene, const geometry::IkSolver& ik,
                                         const MovableObject& object, const Pose& world_T_object,
                                         const std::vector<Grasp>& grasps, const ReachOptions& options = {});

// Convenience: does any entry have kinematic / collision_free set?
bool any_kinematic(const std::vector<GraspReach>& reach);
bool any_collision_free(const std::vector<GraspReach>& reach);
// Every name in any entry's `blocking`, sorted, unique.
std::vector<std::string> all_blocking(const std::vector<GraspReach>& reach);

}  // namespace htamp::scene
