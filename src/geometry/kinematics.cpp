#include "geometry/kinematics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace htamp::geometry {
namespace {

// T <- T * Rot(axis, q). The +z case only mixes two columns, which is what every YuMi joint is.
inline void rotate_z(Pose& t, double q) {
  const double c = std::cos(q), s = std::sin(q);
  const Eigen::Vector3d x = t.linear().col(0);
  const Eigen::Vector3d y = t.linear().col(1);
  t.linear().col(0) = c * x + s * y;
  t.linear().col(1) = c * y - s * x;
}

inline void apply_joint(Pose& t, const Eigen::Vector3d& axis, double q, bool prismatic, bool z_axis) {
  if (prismatic) {
    t.translation() += t.linear() * (axis * q);
  } else if (z_axis) {
    rotate_z(t, q);
  } else {
    t.linear() = t.linear() * Eigen::AngleAxisd(q, axis).toRotationMatrix();
  }
}

bool is_unit_z(const Eigen::Vector3d& a) { return (a - Eigen::Vector3d::UnitZ()).norm() < 1e-12; }

// Columns 0..n-1 of the geometric Jacobian of point p: joint k turns about its frame's axis through its origin.
void fill_jacobian(const Pose* frames, const std::array<Eigen::Vector3d, kArmDof>& axes, const Eigen::Vector3d& p,
                   int n, Eigen::Matrix<double, 6, kArmDof>& jac) {
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d z = frames[k].linear() * axes[k];
    jac.block<3, 1>(0, k) = z.cross(p - frames[k].translation());
    jac.block<3, 1>(3, k) = z;
  }
}

// Value of joint j in a whole-robot state (fixed and unknown joints are 0).
double joint_value(const RobotModel& model, const RobotState& state, int j) {
  const JointInfo& ji = model.joints()[j];
  if (ji.mimic_of >= 0) {
    return ji.mimic_multiplier * joint_value(model, state, ji.mimic_of) + ji.mimic_offset;
  }
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const ArmChain& c = model.arm(arm);
    for (int k = 0; k < kArmDof; ++k) {
      if (c.joints[k] == j) return state.q(arm)[k];
    }
    if (c.finger_joints[0] == j) return state.gripper[arm_index(arm)];
  }
  return 0.0;
}

}  // namespace

void link_poses(const RobotModel& model, const RobotState& state, std::vector<Pose>& out) {
  out.resize(model.links().size());
  for (int l : model.topological_links()) {
    const LinkInfo& link = model.links()[l];
    if (link.parent_joint < 0) {
      out[l] = Pose::Identity();
      continue;
    }
    const JointInfo& j = model.joints()[link.parent_joint];
    Pose t = out[j.parent_link] * j.origin;
    if (j.type != JointInfo::Type::Fixed) {
      apply_joint(t, j.axis, joint_value(model, state, link.parent_joint), j.type == JointInfo::Type::Prismatic,
                  is_unit_z(j.axis));
    }
    out[l] = t;
  }
}

ArmKinematics::ArmKinematics(const RobotModel& model, Arm arm)
    : model_(&model), chain_(&model.arm(arm)), arm_(arm) {
  const ArmChain& c = *chain_;
  const auto& joints = model.joints();
  for (int k = 0; k < kArmDof; ++k) {
    const JointInfo& j = joints[c.joints[k]];
    joint_origin_[k] = k == 0 ? c.world_T_base * j.origin : j.origin;
    axis_[k] = j.axis;
    z_axes_ = z_axes_ && is_unit_z(j.axis);
  }
  const int last = joints[c.joints[kArmDof - 1]].child_link;
  // Fixed transform from link 7 down to a frame below it (checked fixed when the model was loaded).
  auto below_last = [&](int link) {
    Pose t = Pose::Identity();
    for (int cur = link; cur != last;) {
      const JointInfo& j = joints[model.links()[cur].parent_joint];
      t = j.origin * t;
      cur = j.parent_link;
    }
    return t;
  };
  last_T_flange_ = below_last(c.flange_link);
  last_T_tcp_ = below_last(c.tcp_link);

  // World poses of links no joint moves (the body and its parents), for link() on body links.
  const size_t n = model.links().size();
  fixed_link_.assign(n, 0);
  fixed_pose_.assign(n, Pose::Identity());
  for (int l : model.topological_links()) {
    const int pj = model.links()[l].parent_joint;
    if (pj < 0) {
      fixed_link_[l] = 1;
      continue;
    }
    const JointInfo& j = joints[pj];
    if (j.type == JointInfo::Type::Fixed && fixed_link_[j.parent_link]) {
      fixed_link_[l] = 1;
      fixed_pose_[l] = fixed_pose_[j.parent_link] * j.origin;
    }
  }

  slot_of_link_.assign(n, -1);
  for (size_t s = 0; s < c.links.size(); ++s) slot_of_link_[c.links[s]] = static_cast<int>(s);
  steps_.resize(c.links.size());
  for (size_t s = 0; s < c.links.size(); ++s) {
    const int l = c.links[s];
    const JointInfo& j = joints[model.links()[l].parent_joint];
    LinkStep& st = steps_[s];
    st.parent_slot = slot_of_link_[j.parent_link];
    st.origin = st.parent_slot < 0 ? fixed_pose_[j.parent_link] * j.origin : j.origin;
    st.axis = j.axis;
    st.prismatic = j.type == JointInfo::Type::Prismatic;
    st.z_axis = is_unit_z(j.axis);
    st.arm_ancestors = st.parent_slot < 0 ? 0 : steps_[st.parent_slot].arm_ancestors;
    if (j.type == JointInfo::Type::Fixed) continue;
    const int ji = model.links()[l].parent_joint;
    for (int k = 0; k < kArmDof; ++k) {
      if (c.joints[k] == ji) {
        st.var = LinkStep::Var::ArmJoint;
        st.arm_joint = k;
        st.arm_ancestors = k + 1;
      }
    }
    if (c.finger_joints[0] >= 0 && ji == c.finger_joints[0]) {
      st.var = LinkStep::Var::Finger;
    } else if (c.finger_joints[0] >= 0 && j.mimic_of == c.finger_joints[0]) {
      st.var = LinkStep::Var::Finger;
      st.multiplier = j.mimic_multiplier;
      st.offset = j.mimic_offset;
    }
    // Any other movable joint below the arm is held at 0 (the YuMi model has none).
  }
}

Pose ArmKinematics::last_link(const ArmConfig& q, Pose* joint_frames) const {
  Pose t = joint_origin_[0];
  for (int k = 0; k < kArmDof; ++k) {
    if (k > 0) t = t * joint_origin_[k];
    apply_joint(t, axis_[k], q[k], false, z_axes_);
    if (joint_frames != nullptr) joint_frames[k] = t;
  }
  return t;
}

Pose ArmKinematics::tcp(const ArmConfig& q) const { return last_link(q, nullptr) * last_T_tcp_; }

Pose ArmKinematics::flange(const ArmConfig& q) const { return last_link(q, nullptr) * last_T_flange_; }

void ArmKinematics::move(const LinkStep& st, const ArmConfig& q, double gripper_opening, Pose& t) {
  if (st.var == LinkStep::Var::None) return;
  const double v = st.var == LinkStep::Var::ArmJoint ? q[st.arm_joint] : st.multiplier * gripper_opening + st.offset;
  apply_joint(t, st.axis, v, st.prismatic, st.z_axis);
}

Pose ArmKinematics::link_from_slot(const ArmConfig& q, int slot, double gripper_opening) const {
  // Collect the path up to a world-fixed parent, then multiply downwards. Chains are short (< 16 links).
  int path[64];
  int depth = 0;
  for (int s = slot; s >= 0 && depth < 64; s = steps_[s].parent_slot) path[depth++] = s;
  Pose t = Pose::Identity();
  for (int i = depth - 1; i >= 0; --i) {
    const LinkStep& st = steps_[path[i]];
    t = t * st.origin;
    move(st, q, gripper_opening, t);
  }
  return t;
}

Pose ArmKinematics::link(const ArmConfig& q, int link_index, double gripper_opening) const {
  if (link_index < 0 || link_index >= static_cast<int>(slot_of_link_.size())) {
    throw std::out_of_range("ArmKinematics::link: link index " + std::to_string(link_index) + " out of range");
  }
  if (fixed_link_[link_index]) return fixed_pose_[link_index];
  const int slot = slot_of_link_[link_index];
  if (slot < 0) {
    throw std::invalid_argument("ArmKinematics::link: link '" + model_->links()[link_index].name +
                                "' is moved neither by the " + arm_name(arm_) + " arm nor fixed to the body");
  }
  return link_from_slot(q, slot, gripper_opening);
}

void ArmKinematics::arm_link_poses(const ArmConfig& q, double gripper_opening, std::vector<Pose>& out) const {
  out.resize(steps_.size());
  for (size_t s = 0; s < steps_.size(); ++s) {
    const LinkStep& st = steps_[s];
    Pose t = st.parent_slot < 0 ? st.origin : out[st.parent_slot] * st.origin;
    move(st, q, gripper_opening, t);
    out[s] = t;
  }
}

Pose ArmKinematics::tcp_and_jacobian(const ArmConfig& q, Eigen::Matrix<double, 6, kArmDof>& jac) const {
  Pose frames[kArmDof];
  const Pose tcp = last_link(q, frames) * last_T_tcp_;
  fill_jacobian(frames, axis_, tcp.translation(), kArmDof, jac);
  return tcp;
}

Eigen::Matrix<double, 6, kArmDof> ArmKinematics::jacobian(const ArmConfig& q) const {
  Eigen::Matrix<double, 6, kArmDof> jac;
  tcp_and_jacobian(q, jac);
  return jac;
}

Eigen::Matrix<double, 6, kArmDof> ArmKinematics::jacobian(const ArmConfig& q, int link_index) const {
  Eigen::Matrix<double, 6, kArmDof> jac = Eigen::Matrix<double, 6, kArmDof>::Zero();
  if (link_index >= 0 && link_index < static_cast<int>(fixed_link_.size()) && fixed_link_[link_index]) return jac;
  const Pose target = link(q, link_index, 0.0);  // throws for links of the other arm
  const int moved_by = steps_[slot_of_link_[link_index]].arm_ancestors;
  Pose frames[kArmDof];
  last_link(q, frames);
  fill_jacobian(frames, axis_, target.translation(), moved_by, jac);
  return jac;
}

bool ArmKinematics::within_limits(const ArmConfig& q) const {
  for (int k = 0; k < kArmDof; ++k) {
    if (!(q[k] >= chain_->lower[k] && q[k] <= chain_->upper[k])) return false;
  }
  return true;
}

}  // namespace htamp::geometry
