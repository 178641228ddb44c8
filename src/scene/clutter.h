// The paper's cluttered-table problems (§8, Figs. 6-8, Table 1): grasp the red target among N objects,
// side grasps only.
//
// Construction (every property is true by construction and checked by check_clutter_construction):
//  - the red target stands near the middle of the workspace, reachable by both arms;
//  - a ring of blockers stands around it, each a few millimetres to two centimetres away, closer than the
//    gripper's body needs: every side grasp of the target, from any direction, puts the gripper body inside
//    a blocker, so the target is not graspable until some blockers are moved;
//  - an approach corridor from the robot's side is kept free of everything but the ring, so once its ring
//    blockers are moved the target can be grasped;
//  - neighbouring ring blockers stand ring_neighbour_gap apart, and each corridor ring blocker has a side
//    grasp from outside (approach towards the target) whose hand path and open fingers touch no other
//    object, so the corridor ring blockers can be moved one after another;
//  - some objects stand far left (only the left arm reaches them) and far right (only the right arm);
//  - the other objects fill the workspace at random with small gaps, so a larger N leaves less free space
//    to put removed objects and more objects in the arms' way: the problem gets harder as N grows.
// Deterministic in the seed (core/random.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/grasps.h"
#include "scene/overlap.h"
#include "scene/problem.h"

namespace htamp::scene {

struct ClutterParams {
  int objects = 15;                 // N: objects around the target (the target is extra)
  uint64_t seed = 0;
  // Which of the seed's scenes: 0 is the first; a witnessed generator (tamp/clutter_witness.h) moves on to
  // the next when a scene has no witness. Still a function of (N, seed, variant).
  uint64_t variant = 0;
  Table table;                      // from the robot model; the workspace below must lie on it
  // Where objects stand (their whole footprint), world frame, in front of the robot; tuned with the
  // YuMi's side-grasp reachability at table height (tests/scene/clutter_reach_test.cpp proves the result).
  // The general area: mostly reachable by both arms.
  double x_min = 0.22, x_max = 0.52;
  double y_min = -0.36, y_max = 0.36;
  // The far sides, reachable by one arm only: left y in [one_arm_y_min, one_arm_y_max], right mirrored.
  double one_arm_x_min = 0.40, one_arm_x_max = 0.54;
  double one_arm_y_min = 0.395, one_arm_y_max = 0.475;
  double one_arm_max_height = 0.08;  // short, so their side grasps are low (cross reach grows with height)
  int one_arm_objects_per_side = 2; // this many on each far side (one more from N = 30)
  // Target centre range.
  double target_x_min = 0.38, target_x_max = 0.42;
  double target_y_min = -0.03, target_y_max = 0.03;
  // Gap between the target's surface and each ring blocker's.
  double ring_gap_min = 0.006, ring_gap_max = 0.014;
  // Least gap between neighbouring ring blockers: wide enough for an open finger (4 mm slack + 10.9 mm
  // thick) plus grazing margin, so a ring blocker can be side-grasped from outside between its neighbours
  // (the 83 mm gripper body still cannot pass between two blockers to reach the target).
  double ring_neighbour_gap = 0.018;
  // Each corridor ring blocker's outward side grasp (approach towards the target) is kept free: its hand
  // path this far back, and its fingers grown by ring_finger_margin, touch no other object, so the corridor
  // ring blockers can be picked one after another from outside.
  double ring_grasp_path = 0.10;
  double ring_finger_margin = 0.002;
  // Yaw (world) of the kept-free approach corridor's approach direction (0: the gripper moves along +x,
  // i.e. comes from the robot); its half width and length beyond the ring.
  double corridor_yaw = 0.0;
  double corridor_half_width = 0.06;
  double corridor_length = 0.22;
  double min_gap = 0.010;           // between any two objects outside the ring
  int max_attempts_per_object = 4000;
};

struct ClutterScene {
  Problem problem;
  std::string target;                     // "red"
  std::vector<std::string> ring;          // the blockers around the target
  std::vector<std::string> corridor_ring; // ring blockers in the corridor or in the corridor grasp's
                                          // fingers' way: moving these frees a grasp
  std::vector<std::string> left_only;     // placed for the left arm only (far left)
  std::vector<std::string> right_only;    // placed for the right arm only (far right)
};

// Throws InputError for N outside 1..60 or a workspace too small to place them (after many attempts).
ClutterScene generate_clutter(const ClutterParams& params);

// The purely geometric guarantees, checked on the generated problem (independent of IK):
//  - every side grasp of the target (all heights, directions, rolls) puts the gripper body's footprint on a
//    ring blocker's, at a height where they meet;
//  - with the corridor's ring blockers removed, the corridor grasp's gripper body and the hand's
//    approach path along the corridor touch no object;
//  - every corridor ring blocker has a side grasp (ring_grasp) whose hand path and open fingers touch no
//    other object in the initial scene.
// Returns "" when they hold, else what fails.
std::string check_clutter_construction(const ClutterScene& scene, const GripperGeometry& gripper = {});

// The side grasp of a ring blocker from outside: the one whose approach points most directly at the target
// (nullptr when the blocker has no side grasp).
const Grasp* ring_grasp(const std::vector<Grasp>& grasps, const MovableObject& blocker, const MovableObject& target);

// The gripper body (hand box, flange to fingers' base) as an upright solid for a side grasp of an object
// standing at world_T_object, extended backwards along the approach by `extra_back` (the hand's path).
UprightSolid side_grasp_hand_solid(const Pose& world_T_object, const Grasp& grasp, double extra_back,
                                   const GripperGeometry& gripper = {});
// The two fingers, open at the grasp's opening, for a side grasp, grown by `margin` on every side.
std::array<UprightSolid, 2> side_grasp_finger_solids(const Pose& world_T_object, const Grasp& grasp, double margin,
                                                     const GripperGeometry& gripper = {});

}  // namespace htamp::scene
