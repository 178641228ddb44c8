// Grasp frames per object: the paper's predefined top grasps and side grasps at heights (§5), as data that
// the HTAMP heuristic, the scripted pick-and-place and the scene proofs all share.
//
// TCP convention (see ../shared/yumi/facts.md §7): the TCP is 0.1142 m along the flange's z; its z axis is
// the approach direction (pointing from the gripper into the object) and the fingers close along its x
// axis. A grasp is the TCP pose in the object's frame at the moment the fingers close; the pre-grasp is the
// same pose backed off along -z (away from the object) by `pregrasp_distance`.
//
// Where the TCP sits along the approach: the gripper body's front face is 0.021 m behind the TCP and the
// fingertips 0.022 m ahead of it. The TCP goes to the object's centre when the object is thin enough
// (half depth <= kTcpDepth), else kTcpDepth behind its near face, so the body never touches the object.
#pragma once

#include <string>
#include <vector>

#include "scene/problem.h"

namespace htamp::scene {

// The YuMi servo gripper numbers the grasp generator needs (facts §7).
struct GripperGeometry {
  double max_opening = 0.025;         // per finger (total 0.05)
  double min_width = 0.005;           // thinner objects are not graspable
  double width_margin = 0.004;        // total clearance wanted around the object when open (max width 0.046)
  double opening_slack = 0.004;       // per finger beyond half the width when pre-grasping
  double tcp_depth = 0.018;           // kTcpDepth above: TCP at most this far behind the near face
  double tcp_offset = 0.1142;         // TCP along the flange's z
  double body_length = 0.0931;        // gripper body from the flange along z
  double body_half_width = 0.0416;    // gripper body half extent along the closing direction (flange x)
  double body_half_height = 0.0345;   // gripper body half extent across the fingers' plane (flange y)
  double finger_start = 0.0837;       // fingers span flange z from here ...
  double finger_end = 0.1359;         // ... to the fingertips
  double finger_thickness = 0.0109;   // along the closing direction
  double finger_half_width = 0.0106;  // fingers' half extent across the fingers' plane
  double clearance = 0.006;           // wanted gap between the gripper body and the support surface
  double pregrasp_distance = 0.06;    // back-off along -approach for the pre-grasp
};

struct Grasp {
  enum class Kind { Top, Side };
  Kind kind = Kind::Side;
  std::string name;                   // e.g. "side_h0.50_a090_r0": height fraction, approach yaw (deg), roll
  Pose object_T_tcp = Pose::Identity();
  double width = 0;                   // object width between the fingers (m)
  double opening = 0;                 // per-finger opening to approach with (m)
  double height = 0;                  // TCP height above the object's bottom (m)
  double shift = 0;                   // top grasps: TCP off the top face's centre across the fingers (m)
  double pregrasp_distance = 0.06;

  Eigen::Vector3d approach() const { return object_T_tcp.linear().col(2); }  // in the object frame
  Pose object_T_pregrasp() const;
};

// Every grasp the policy allows for the object, in a deterministic order (top grasps first, then side
// grasps by height, approach direction and roll). A side-grasp height is moved into the band where the
// gripper body stays off the object's support surface and the fingers stay on the object (duplicates
// dropped); an object shorter than that band has no side grasp. Widths the gripper cannot span are left out.
std::vector<Grasp> object_grasps(const MovableObject& object, const GraspPolicy& policy,
                                 const GripperGeometry& gripper = {});
std::vector<Grasp> object_grasps(const Problem& problem, const MovableObject& object,
                                 const GripperGeometry& gripper = {});

// World TCP pose for a grasp of an object standing at world_T_object.
inline Pose grasp_world_tcp(const Pose& world_T_object, const Grasp& grasp) {
  return world_T_object * grasp.object_T_tcp;
}

// Can the gripper close on this width at all (min_width .. 2 max_opening - width_margin)?
bool graspable_width(double width, const GripperGeometry& gripper = {});

}  // namespace htamp::scene
