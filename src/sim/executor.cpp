#include "sim/executor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include "core/error.h"
#include "plan/trajectory_sampler.h"

namespace htamp::sim {
namespace {

const char* kArmKey[2] = {"left", "right"};

[[noreturn]] void plan_error(const std::string& source, const std::string& path, const std::string& what) {
  throw InputError(SourceLocation{source, 0, 0}, path + ": " + what);
}

bool is_movable_object(const mjModel* m, int body) {
  return body > 0 && m->body_jntnum[body] == 1 && m->jnt_type[m->body_jntadr[body]] == mjJNT_FREE;
}

// Plan row columns -> binding joint indices, from the plan's joint names (or the identity).
std::vector<int> column_map(const std::vector<std::string>& plan_joints, const ArmBinding& arm,
                            const std::string& source, int a) {
  std::vector<int> map;
  if (plan_joints.empty()) {
    for (std::size_t i = 0; i < arm.joints.size(); ++i) map.push_back(static_cast<int>(i));
    return map;
  }
  const std::string path = std::string("joints.") + kArmKey[a];
  if (plan_joints.size() != arm.joints.size())
    plan_error(source, path, "names " + std::to_string(plan_joints.size()) + " joints, the " + kArmKey[a] +
                                 " arm has " + std::to_string(arm.joints.size()));
  for (std::size_t c = 0; c < plan_joints.size(); ++c) {
    auto it = std::find(arm.joints.begin(), arm.joints.end(), plan_joints[c]);
    if (it == arm.joints.end())
      plan_error(source, path + "[" + std::to_string(c) + "]",
                 "unknown joint '" + plan_joints[c] + "' (not a " + kArmKey[a] + " arm joint)");
    int j = static_cast<int>(it - arm.joints.begin());
    if (std::find(map.begin(), map.end(), j) != map.end())
      plan_error(source, path + "[" + std::to_string(c) + "]", "joint '" + plan_joints[c] + "' named twice");
    map.push_back(j);
  }
  return map;
}

}  // namespace

std::string grasp_weld_name(int arm, const std::string& object) {
  return std::string("grasp_") + kArmKey[arm] + "_" + object;
}

void check_plan_against_model(const plan::HybridPlan& plan, const mjModel* m, const RobotBinding& binding,
                              const std::string& source) {
  std::size_t width[2];
  for (int a = 0; a < 2; ++a) {
    column_map(plan.joints[a], binding.arm[a], source, a);
    width[a] = binding.arm[a].joints.size();
    if (!plan.initial.arm[a].empty() && plan.initial.arm[a].size() != width[a])
      plan_error(source, std::string("initial.") + kArmKey[a],
                 "has " + std::to_string(plan.initial.arm[a].size()) + " values, the arm has " +
                     std::to_string(width[a]) + " joints");
  }
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const plan::PlanStep& s = plan.steps[i];
    const std::string path = "steps[" + std::to_string(i) + "]";
    if (!s.object.empty()) {
      int body = mj_name2id(m, mjOBJ_BODY, s.object.c_str());
      if (!is_movable_object(m, body)) plan_error(source, path + ".object", "unknown object '" + s.object + "'");
    }
    if (s.kind != plan::StepKind::Trajectory) continue;
    std::size_t want = s.arm == plan::PlanArm::Both ? width[0] + width[1] : width[s.arm == plan::PlanArm::Left ? 0 : 1];
    if (s.positions.front().size() != want)
      plan_error(source, path + ".positions",
                 "rows have " + std::to_string(s.positions.front().size()) + " values, arm '" +
                     plan::plan_arm_name(s.arm) + "' needs " + std::to_string(want));
  }
}

Executor::Executor(mjModel* m, mjData* d, const RobotBinding& binding)
    : m_(m), d_(d), binding_(binding), robot_(resolve_robot(m, binding)) {}

double Executor::gripper_ctrl(int arm) const {
  const ResolvedArm& ra = robot_.arm[arm];
  return ra.finger_actuator.empty() ? 0.0 : ctrl_hold_[ra.finger_actuator.front()];
}

void Executor::set_gripper_ctrl(int arm, double opening) {
  for (int act : robot_.arm[arm].finger_actuator) ctrl_hold_[act] = opening;
}

void Executor::apply_initial(const plan::HybridPlan& plan) {
  ctrl_hold_.assign(m_->nu, 0.0);
  for (int a = 0; a < 2; ++a) {
    map_[a].column_to_joint = column_map(plan.joints[a], binding_.arm[a], "plan", a);
    const ResolvedArm& ra = robot_.arm[a];
    if (!plan.initial.arm[a].empty()) {
      for (std::size_t c = 0; c < plan.initial.arm[a].size(); ++c)
        d_->qpos[ra.qpos[map_[a].column_to_joint[c]]] = plan.initial.arm[a][c];
    }
    if (plan.initial.gripper[a])
      for (int q : ra.finger_qpos) d_->qpos[q] = *plan.initial.gripper[a];
    for (std::size_t j = 0; j < ra.joint.size(); ++j) {
      d_->qvel[ra.dof[j]] = 0;
      ctrl_hold_[ra.actuator[j]] = d_->qpos[ra.qpos[j]];
    }
    if (!ra.finger_qpos.empty()) set_gripper_ctrl(a, d_->qpos[ra.finger_qpos.front()]);
  }
  for (int i = 0; i < m_->neq; ++i) {
    // Every grasp weld starts off: objects are free until a weld grasp attaches them.
    const char* name = mj_id2name(m_, mjOBJ_EQUALITY, i);
    if (name && std::string(name).rfind("grasp_", 0) == 0) m_->eq_active[i] = 0;
  }
  mj_forward(m_, d_);
}

void Executor::physics_step(const ExecutionOptions& options, const std::vector<double>& qvel_ref) {
  mj_step1(m_, d_);
  // Feed-forward, as a real arm controller does: cancel gravity and Coriolis forces (MuJoCo 2.2 has no
  // gravcomp attribute) and the joint damping at the reference velocity, so the position gains only have
  // to correct tracking errors.
  for (int dof : robot_.robot_dofs) {
    d_->qfrc_applied[dof] = options.gravity_compensation ? d_->qfrc_bias[dof] : 0.0;
    d_->qfrc_applied[dof] += m_->dof_damping[dof] * qvel_ref[dof];
  }
  std::copy(ctrl_hold_.begin(), ctrl_hold_.end(), d_->ctrl);
  mj_step2(m_, d_);
}

void Executor::switch_weld(int arm, const std::string& object, bool on) {
  const std::string name = grasp_weld_name(arm, object);
  int eq = mj_name2id(m_, mjOBJ_EQUALITY, name.c_str());
  if (eq < 0) throw InputError("the scene has no weld '" + name + "' for a weld grasp");
  if (on) {
    // Store the current hand->object pose as the weld's relative pose, or the weld would snap the object to
    // the pose stored at compile time. eq_data: anchor (3), relative position (3), relative quaternion (4).
    const int b1 = m_->eq_obj1id[eq], b2 = m_->eq_obj2id[eq];
    mjtNum dp[3], rel[3], q1inv[4], relq[4];
    mju_sub3(dp, d_->xpos + 3 * b2, d_->xpos + 3 * b1);
    mju_negQuat(q1inv, d_->xquat + 4 * b1);
    mju_rotVecQuat(rel, dp, q1inv);
    mju_mulQuat(relq, q1inv, d_->xquat + 4 * b2);
    mjtNum* data = m_->eq_data + mjNEQDATA * eq;
    mju_zero3(data);
    mju_copy3(data + 3, rel);
    mju_copy4(data + 6, relq);
  }
  m_->eq_active[eq] = on ? 1 : 0;
}

bool Executor::rests_on_something(int body) const {
  for (int i = 0; i < d_->ncon; ++i) {
    const int b1 = m_->geom_bodyid[d_->contact[i].geom1], b2 = m_->geom_bodyid[d_->contact[i].geom2];
    if (b1 != body && b2 != body) continue;
    if (!robot_.is_robot_body[b1 == body ? b2 : b1]) return true;
  }
  return false;
}

double Executor::lower_until_contact(int arm, int body, const ExecutionOptions& o, std::vector<double>& qvel_ref,
                                     const std::function<void()>& after_step) {
  const ResolvedArm& ra = robot_.arm[arm];
  const int n = static_cast<int>(ra.joint.size());
  const double dt = m_->opt.timestep;
  std::vector<mjtNum> jacp(3 * m_->nv), jacr(3 * m_->nv);
  double lowered = 0;
  while (lowered < o.release_search && !rests_on_something(body)) {
    // Damped least squares on the TCP's 6-D Jacobian: straight down, no turn.
    mj_jacSite(m_, d_, jacp.data(), jacr.data(), ra.tcp_site);
    Eigen::MatrixXd jac(6, n);
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < 3; ++k) {
        jac(k, j) = jacp[k * m_->nv + ra.dof[j]];
        jac(3 + k, j) = jacr[k * m_->nv + ra.dof[j]];
      }
    Eigen::VectorXd twist = Eigen::VectorXd::Zero(6);
    twist(2) = -o.release_speed;
    const Eigen::MatrixXd jjt = jac * jac.transpose() + 1e-4 * Eigen::MatrixXd::Identity(6, 6);
    const Eigen::VectorXd qdot = jac.transpose() * jjt.ldlt().solve(twist);
    for (int j = 0; j < n; ++j) {
      ctrl_hold_[ra.actuator[j]] += qdot(j) * dt;
      qvel_ref[ra.dof[j]] = qdot(j);
    }
    physics_step(o, qvel_ref);
    after_step();
    lowered += o.release_speed * dt;
  }
  for (int j = 0; j < n; ++j) qvel_ref[ra.dof[j]] = 0;
  return lowered;
}

ObservedState Executor::observe() const {
  ObservedState o;
  o.time = d_->time;
  for (int a = 0; a < 2; ++a)
    for (std::size_t j = 0; j < robot_.arm[a].qpos.size() && j < static_cast<std::size_t>(geometry::kArmDof); ++j)
      o.arm[a][static_cast<int>(j)] = d_->qpos[robot_.arm[a].qpos[j]];
  o.object_pose = [m = m_, d = d_](const std::string& name) -> std::optional<geometry::Pose> {
    const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (!is_movable_object(m, body)) return std::nullopt;
    const mjtNum* q = d->xquat + 4 * body;
    geometry::Pose p = geometry::Pose::Identity();
    p.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    p.translation() = Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
    return p;
  };
  return o;
}

ExecutionResult Executor::run(const plan::HybridPlan& plan, const ExecutionOptions& options) {
  apply_initial(plan);
  ExecutionResult result;
  ExecutionObserver* obs = options.observer;
  if (obs) obs->on_start(m_, d_);
  const double dt = m_->opt.timestep;
  std::vector<double> qvel_ref(m_->nv, 0.0);
  plan::Setpoint sp;

  auto hold_for = [&](double duration, int step_index, auto&& before_each) {
    const long n = std::max(1L, std::lround(std::ceil(duration / dt - 1e-9)));
    for (long k = 1; k <= n; ++k) {
      before_each(std::min(duration, k * dt));
      physics_step(options, qvel_ref);
      ++result.physics_steps;
      if (obs) obs->on_physics_step(m_, d_, step_index);
    }
  };

  // A monitor revises the steps still to come: it works on a copy, the caller's plan stays as written.
  std::vector<plan::PlanStep> monitored;
  if (options.monitor) monitored = plan.steps;
  const std::vector<plan::PlanStep>& steps = options.monitor ? monitored : plan.steps;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (options.monitor) {
      options.monitor->before_step(observe(), static_cast<int>(i), monitored);
      if (monitored.size() != plan.steps.size()) throw std::logic_error("a step monitor changed the number of steps");
    }
    const plan::PlanStep& s = steps[i];
    StepRecord rec;
    rec.start_time = d_->time;
    if (!s.object.empty()) result.manipulated.insert(s.object);
    const int idx = static_cast<int>(i);
    switch (s.kind) {
      case plan::StepKind::Trajectory: {
        const int first = s.arm == plan::PlanArm::Right ? 1 : 0;
        const int last = s.arm == plan::PlanArm::Left ? 0 : 1;
        hold_for(s.end_time(), idx, [&](double t) {
          plan::sample_trajectory(s, t, sp);
          std::size_t col = 0;
          for (int a = first; a <= last; ++a) {
            const ResolvedArm& ra = robot_.arm[a];
            for (std::size_t c = 0; c < ra.joint.size(); ++c, ++col) {
              const int j = map_[a].column_to_joint[c];
              ctrl_hold_[ra.actuator[j]] = sp.position[col];
              qvel_ref[ra.dof[j]] = sp.velocity[col];
            }
          }
        });
        std::fill(qvel_ref.begin(), qvel_ref.end(), 0.0);
        break;
      }
      case plan::StepKind::Gripper: {
        const int a = s.arm == plan::PlanArm::Right ? 1 : 0;
        const ResolvedArm& ra = robot_.arm[a];
        if (ra.finger_actuator.empty()) break;
        const int act = ra.finger_actuator.front();
        const bool limited = m_->actuator_ctrllimited[act];
        const double lo = limited ? m_->actuator_ctrlrange[2 * act] : 0.0;
        const double hi = limited ? m_->actuator_ctrlrange[2 * act + 1]
                                  : m_->jnt_range[2 * ra.finger_joint.front() + 1];
        const double from = gripper_ctrl(a);
        const double to = s.command == plan::GripperCommand::Close ? lo : std::clamp(s.opening.value_or(hi), lo, hi);
        if (s.command == plan::GripperCommand::Open && !s.object.empty() && options.release_search > 0)
          lower_until_contact(a, mj_name2id(m_, mjOBJ_BODY, s.object.c_str()), options, qvel_ref, [&] {
            ++result.physics_steps;
            if (obs) obs->on_physics_step(m_, d_, idx);
          });
        if (options.weld_grasps && s.command == plan::GripperCommand::Open && !s.object.empty())
          switch_weld(a, s.object, false);
        // The fingers travel during the first half of the step and then hold (closing: squeeze).
        const double ramp = 0.5 * s.duration;
        hold_for(s.duration, idx, [&](double t) { set_gripper_ctrl(a, from + (to - from) * std::min(1.0, t / ramp)); });
        if (options.weld_grasps && s.command == plan::GripperCommand::Close && !s.object.empty())
          switch_weld(a, s.object, true);
        break;
      }
      case plan::StepKind::Wait:
        hold_for(s.duration, idx, [](double) {});
        break;
    }
    rec.end_time = d_->time;
    result.steps.push_back(rec);
    if (obs) obs->on_step_end(m_, d_, idx, s.action);
  }
  if (options.settle_time > 0) hold_for(options.settle_time, static_cast<int>(plan.steps.size()), [](double) {});
  if (obs) obs->on_step_end(m_, d_, static_cast<int>(plan.steps.size()), "settled");
  result.sim_time = d_->time;
  result.diverged = d_->warning[mjWARN_BADQACC].number > 0;
  for (int i = 0; i < m_->nq && !result.diverged; ++i) result.diverged = !std::isfinite(d_->qpos[i]);
  return result;
}

}  // namespace htamp::sim
