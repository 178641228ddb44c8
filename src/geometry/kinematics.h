// Forward kinematics and the geometric Jacobian over a RobotModel. Pure functions of (model, joint values).
#pragma once

#include <vector>

#include "geometry/robot_model.h"

namespace htamp::geometry {

// World poses of every link for a whole-robot state; out is resized to model.links().size().
void link_poses(const RobotModel& model, const RobotState& state, std::vector<Pose>& out);

// Fast per-arm FK: precomputes the chain once, then evaluates without allocation.
class ArmKinematics {
 public:
  ArmKinematics(const RobotModel& model, Arm arm);

  Arm arm() const { return arm_; }
  const ArmChain& chain() const { return *chain_; }

  Pose tcp(const ArmConfig& q) const;      // world_T_tcp
  Pose flange(const ArmConfig& q) const;   // world_T_flange
  // World pose of any link moved by this arm (fingers at the given opening) or of a body link.
  Pose link(const ArmConfig& q, int link_index, double gripper_opening = 0.0) const;
  // World poses of every link of chain().links, in that order (fingers at the given opening).
  void arm_link_poses(const ArmConfig& q, double gripper_opening, std::vector<Pose>& out) const;

  // Geometric Jacobian of the TCP (or the given link) in the world frame: rows (v_x, v_y, v_z, w_x, w_y, w_z).
  Eigen::Matrix<double, 6, kArmDof> jacobian(const ArmConfig& q) const;
  Eigen::Matrix<double, 6, kArmDof> jacobian(const ArmConfig& q, int link_index) const;

  bool within_limits(const ArmConfig& q) const;

  // TCP pose and its Jacobian from one chain product (what IK evaluates per iteration). No allocation.
  Pose tcp_and_jacobian(const ArmConfig& q, Eigen::Matrix<double, 6, kArmDof>& jac) const;

 private:
  // How one link of chain().links is placed relative to its parent, precomputed at construction.
  struct LinkStep {
    int parent_slot = -1;        // index into chain().links of the parent link, -1: parent is fixed in the world
    Pose origin;                 // parent_T_joint at 0 (for parent_slot -1 already prefixed by world_T_parent)
    Eigen::Vector3d axis;        // joint axis in the child frame
    enum class Var { None, ArmJoint, Finger } var = Var::None;
    int arm_joint = -1;          // 0..6 for Var::ArmJoint
    double multiplier = 1, offset = 0;  // Var::Finger: value = multiplier * opening + offset
    bool prismatic = false;
    bool z_axis = false;         // axis is +z (cheaper rotation)
    int arm_ancestors = 0;       // how many arm joints (a prefix of the chain) move this link
  };

  // Chain product up to link 7; optionally records every joint frame for the Jacobian.
  Pose last_link(const ArmConfig& q, Pose* joint_frames) const;
  Pose link_from_slot(const ArmConfig& q, int slot, double gripper_opening) const;
  static void move(const LinkStep& st, const ArmConfig& q, double gripper_opening, Pose& t);  // t <- t * motion

  const RobotModel* model_;     // not owned; must outlive this object
  const ArmChain* chain_;
  Arm arm_;
  std::array<Pose, kArmDof> joint_origin_;    // parent_T_joint; [0] includes world_T_base
  std::array<Eigen::Vector3d, kArmDof> axis_;
  bool z_axes_ = true;                         // every arm axis is +z: cheaper rotation
  Pose last_T_flange_, last_T_tcp_;            // link 7 to flange / tcp (fixed joints)
  std::vector<LinkStep> steps_;                // one per chain().links entry
  std::vector<int> slot_of_link_;              // model link -> index in chain().links, or -1
  std::vector<int> fixed_link_;                // model link -> 1 if no joint moves it (body links), else 0
  std::vector<Pose> fixed_pose_;               // world pose of those links
};

}  // namespace htamp::geometry
