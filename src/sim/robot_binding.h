// Which names in a MuJoCo model make up the robot the executor drives: the arm joints in plan order, the
// finger joints, the bodies that touch a grasped object, the hand body that weld grasps attach to, and the
// TCP site. yumi_binding() gives the names used by mjcf/yumi.xml; tests use bindings of their own models.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace htamp::sim {

struct ArmBinding {
  std::vector<std::string> joints;         // arm joints, in the order of a plan's rows (YuMi: ABB 1,2,7,3,4,5,6)
  std::vector<std::string> finger_joints;  // prismatic finger joints; opening = joint value (m)
  std::vector<std::string> finger_bodies;  // one body per finger (for "both fingers touch the object")
  std::string hand_body;                   // body1 of this arm's grasp welds
  std::string tcp_site;                    // the tool centre point
};

struct RobotBinding {
  ArmBinding arm[2];  // indexed left = 0, right = 1
};

RobotBinding yumi_binding();

// Ids of the bound names in one compiled model.
struct ResolvedArm {
  std::vector<int> joint;            // model joint ids, binding order
  std::vector<int> qpos;             // their qpos addresses
  std::vector<int> dof;              // their dof addresses
  std::vector<int> actuator;         // the position actuator driving each joint
  std::vector<int> finger_joint;     // finger joint ids
  std::vector<int> finger_qpos;
  std::vector<int> finger_actuator;  // actuators driving a finger joint (one per finger, or one if coupled)
  std::vector<int> finger_body;
  int hand_body = -1;
  int tcp_site = -1;
};

struct ResolvedRobot {
  ResolvedArm arm[2];
  std::vector<int> robot_dofs;       // every dof of the arm and finger joints (gravity compensation)
  std::vector<char> is_robot_body;   // per body: moved by the robot's joints (nbody entries)
};

// Throws htamp::InputError naming the first missing joint, body, site or actuator.
ResolvedRobot resolve_robot(const mjModel* m, const RobotBinding& binding);

// The position actuator whose transmission is joint `joint_id`, or -1.
int actuator_for_joint(const mjModel* m, int joint_id);

}  // namespace htamp::sim
