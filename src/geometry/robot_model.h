// The YuMi as a kinematic tree loaded from URDF (urdfdom), flattened into plain arrays for fast FK.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/types.h"

namespace htamp::geometry {

struct JointInfo {
  enum class Type { Revolute, Prismatic, Fixed };
  std::string name;
  Type type = Type::Fixed;
  int parent_link = -1;                         // index into RobotModel::links()
  int child_link = -1;
  Pose origin = Pose::Identity();               // parent_T_child at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the child frame (URDF convention)
  double lower = 0, upper = 0;                  // rad or m
  double max_velocity = 0;                      // rad/s or m/s
  double max_effort = 0;                        // N·m or N
  int mimic_of = -1;                            // joint index this one mimics (gripper fingers), else -1
  double mimic_multiplier = 1.0;                // value = multiplier * value(mimic_of) + offset
  double mimic_offset = 0.0;
};

struct LinkInfo {
  std::string name;
  int parent_joint = -1;                        // -1 for the root link
  std::vector<PlacedShape> collision;           // link_T_shape
};

// One 7-DOF arm with its gripper.
struct ArmChain {
  Arm arm = Arm::Left;
  std::array<int, kArmDof> joints{};            // joint indices in chain order (ABB 1, 2, 7, 3, 4, 5, 6)
  std::vector<int> links;                       // every link this arm moves (arm links, gripper, fingers)
  int flange_link = -1;                         // ABB tool0
  int tcp_link = -1;                            // flange + 0.1142 m along z
  std::array<int, 2> finger_joints{-1, -1};     // prismatic finger joints (second mimics the first)
  Pose world_T_base = Pose::Identity();         // pose of joint 1's parent link (the body) in the world
  ArmConfig lower, upper, max_velocity;         // limits in chain order
};

class RobotModel {
 public:
  // Throws htamp::InputError naming the file (and, where urdfdom gives it, what is wrong) for a missing,
  // malformed or structurally unexpected URDF (missing arm joints, flange or tcp frames).
  static RobotModel from_urdf_file(const std::string& path);
  static RobotModel from_urdf_string(const std::string& xml, const std::string& source_name);

  // The repository's model: <source>/mjcf/yumi.urdf, or $HTAMP_MODEL_DIR/yumi.urdf (geometry/model_paths.h).
  static std::string default_urdf_path();

  const std::vector<LinkInfo>& links() const { return links_; }
  const std::vector<JointInfo>& joints() const { return joints_; }
  int link_index(std::string_view name) const;   // -1 if absent
  int joint_index(std::string_view name) const;  // -1 if absent
  const ArmChain& arm(Arm a) const { return arms_[arm_index(a)]; }
  int root_link() const { return root_link_; }
  // Links in an order where every parent comes before its children.
  const std::vector<int>& topological_links() const { return topo_links_; }

 private:
  std::vector<LinkInfo> links_;
  std::vector<JointInfo> joints_;
  std::array<ArmChain, 2> arms_;
  std::vector<int> topo_links_;
  int root_link_ = -1;
};

}  // namespace htamp::geometry
