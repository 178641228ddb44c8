#include "sim/robot_binding.h"

#include "core/error.h"

namespace htamp::sim {

RobotBinding yumi_binding() {
  RobotBinding b;
  const char* suffix[2] = {"l", "r"};
  // Chain order: ABB axes 1, 2, 7, 3, 4, 5, 6 (shared/yumi facts, §0).
  const char* axes[7] = {"1", "2", "7", "3", "4", "5", "6"};
  for (int a = 0; a < 2; ++a) {
    ArmBinding& arm = b.arm[a];
    std::string s = suffix[a];
    for (const char* axis : axes) arm.joints.push_back(std::string("yumi_joint_") + axis + "_" + s);
    arm.finger_joints = {"gripper_" + s + "_joint", "gripper_" + s + "_joint_m"};
    arm.finger_bodies = {"gripper_" + s + "_finger_r", "gripper_" + s + "_finger_l"};
    arm.hand_body = "yumi_flange_" + s;  // carries the gripper body and both fingers
    arm.tcp_site = "tcp_" + s;
  }
  return b;
}

int actuator_for_joint(const mjModel* m, int joint_id) {
  for (int i = 0; i < m->nu; ++i)
    if (m->actuator_trntype[i] == mjTRN_JOINT && m->actuator_trnid[2 * i] == joint_id) return i;
  return -1;
}

namespace {

int require_id(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(std::string("robot model has no ") + what + " '" + name + "'");
  return id;
}

void mark_robot_bodies(const mjModel* m, const std::vector<int>& joints, std::vector<char>& is_robot) {
  // A body is moved by the robot if one of its ancestors (or itself) carries a robot joint.
  std::vector<char> carries(m->nbody, 0);
  for (int j : joints) carries[m->jnt_bodyid[j]] = 1;
  for (int b = 1; b < m->nbody; ++b) {
    // Bodies are numbered so that parents come first.
    if (carries[b] || is_robot[m->body_parentid[b]]) is_robot[b] = 1;
  }
}

}  // namespace

ResolvedRobot resolve_robot(const mjModel* m, const RobotBinding& binding) {
  ResolvedRobot r;
  std::vector<int> all_joints;
  for (int a = 0; a < 2; ++a) {
    const ArmBinding& in = binding.arm[a];
    ResolvedArm& out = r.arm[a];
    for (const std::string& name : in.joints) {
      int j = require_id(m, mjOBJ_JOINT, name, "joint");
      int act = actuator_for_joint(m, j);
      if (act < 0) throw InputError("robot model has no actuator driving joint '" + name + "'");
      out.joint.push_back(j);
      out.qpos.push_back(m->jnt_qposadr[j]);
      out.dof.push_back(m->jnt_dofadr[j]);
      out.actuator.push_back(act);
      all_joints.push_back(j);
    }
    for (const std::string& name : in.finger_joints) {
      int j = require_id(m, mjOBJ_JOINT, name, "finger joint");
      out.finger_joint.push_back(j);
      out.finger_qpos.push_back(m->jnt_qposadr[j]);
      int act = actuator_for_joint(m, j);
      if (act >= 0) out.finger_actuator.push_back(act);
      all_joints.push_back(j);
    }
    if (!in.finger_joints.empty() && out.finger_actuator.empty())
      throw InputError("robot model has no actuator driving the fingers of arm " + std::to_string(a));
    for (const std::string& name : in.finger_bodies) out.finger_body.push_back(require_id(m, mjOBJ_BODY, name, "body"));
    out.hand_body = require_id(m, mjOBJ_BODY, in.hand_body, "body");
    out.tcp_site = require_id(m, mjOBJ_SITE, in.tcp_site, "site");
  }
  for (int j : all_joints) r.robot_dofs.push_back(m->jnt_dofadr[j]);
  r.is_robot_body.assign(m->nbody, 0);
  mark_robot_bodies(m, all_joints, r.is_robot_body);
  return r;
}

}  // namespace htamp::sim
