#include "baselines/mujoco_propagator.h"

#include <algorithm>
#include <cmath>

#include "plan/path_timing.h"
#include "sim/executor.h"

namespace htamp::baselines {

MujocoPropagator::MujocoPropagator(const scene::Problem& problem, const PropagatorOptions& options)
    : problem_(problem),
      options_(options),
      binding_(sim::yumi_binding()),
      scene_(sim::build_scene(problem, options.scene)),
      robot_(sim::resolve_robot(scene_.model.get(), binding_)),
      data_(sim::make_data(scene_.model.get())),
      kinematics_(sim::make_data(scene_.model.get())) {
  const mjModel* m = scene_.model.get();
  layout_.nq = m->nq;
  layout_.nv = m->nv;
  layout_.nu = m->nu;
  qvel_ref_.assign(m->nv, 0.0);
  // A body belongs to an arm when that arm's first joint moves it.
  robot_geom_arm_.assign(m->ngeom, -1);
  is_table_geom_.assign(m->ngeom, 0);
  for (int g : scene_.index.table_geoms) is_table_geom_[g] = 1;
  for (int g : scene_.index.floor_geoms) is_table_geom_[g] = 1;
  for (int a = 0; a < 2; ++a) {
    const int root = m->jnt_bodyid[robot_.arm[a].joint.front()];
    for (int g = 0; g < m->ngeom; ++g) {
      for (int b = m->geom_bodyid[g]; b > 0; b = m->body_parentid[b])
        if (b == root) robot_geom_arm_[g] = static_cast<char>(a);
    }
  }
}

double MujocoPropagator::propagation_duration() const {
  return options_.physics_steps_per_propagation * scene_.model->opt.timestep;
}

double MujocoPropagator::knot_time(long steps) const {
  return steps == 0 ? 0.0 : (static_cast<double>(steps) + 0.5) * scene_.model->opt.timestep;
}

plan::PlanInitial MujocoPropagator::plan_initial() const {
  plan::PlanInitial init;
  init.gripper[options_.arm] = options_.start_opening;
  return init;
}

std::vector<double> MujocoPropagator::start_state() {
  mjModel* m = scene_.model.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  sim::apply_robot_start(m, d, problem_, binding_);
  // The executor's own start: an empty plan with this initial, no settling.
  plan::HybridPlan empty;
  empty.initial = plan_initial();
  sim::ExecutionOptions exec;
  exec.settle_time = 0;
  sim::Executor(m, d, binding_).run(empty, exec);
  // The setpoints the executor then holds (its ctrl_hold_): every joint where it stands.
  for (const sim::ResolvedArm& arm : robot_.arm) {
    for (std::size_t j = 0; j < arm.joint.size(); ++j) d->ctrl[arm.actuator[j]] = d->qpos[arm.qpos[j]];
    for (int act : arm.finger_actuator) d->ctrl[act] = d->qpos[arm.finger_qpos.front()];
  }
  std::vector<double> state(layout_.size());
  std::vector<double> knot(7);
  const sim::ResolvedArm& ra = robot_.arm[options_.arm];
  for (int j = 0; j < 7; ++j) knot[j] = d->ctrl[ra.actuator[j]];
  store(d, 0, knot.data(), violates(d) == Violation::None, state.data());
  return state;
}

void MujocoPropagator::restore(const double* s, mjData* d) const {
  const StateLayout& l = layout_;
  d->time = s[StateLayout::kTime];
  std::copy(s + StateLayout::kQpos, s + StateLayout::kQpos + l.nq, d->qpos);
  std::copy(s + l.qvel(), s + l.qvel() + l.nv, d->qvel);
  std::copy(s + l.warmstart(), s + l.warmstart() + l.nv, d->qacc_warmstart);
  std::copy(s + l.ctrl(), s + l.ctrl() + l.nu, d->ctrl);
}

void MujocoPropagator::load(const double* s, mjData* d) const {
  restore(s, d);
  mj_kinematics(scene_.model.get(), d);
  mj_comPos(scene_.model.get(), d);
}

void MujocoPropagator::store(const mjData* d, long steps, const double* knot, bool valid, double* s) const {
  const StateLayout& l = layout_;
  const int site = robot_.arm[options_.arm].tcp_site;
  s[StateLayout::kSteps] = static_cast<double>(steps);
  s[StateLayout::kValid] = valid ? 1.0 : 0.0;
  std::copy(d->site_xpos + 3 * site, d->site_xpos + 3 * site + 3, s + StateLayout::kTcp);
  std::copy(d->site_xmat + 9 * site, d->site_xmat + 9 * site + 9, s + StateLayout::kTcpMat);
  std::copy(knot, knot + 7, s + StateLayout::kKnot);
  s[StateLayout::kTime] = d->time;
  std::copy(d->qpos, d->qpos + l.nq, s + StateLayout::kQpos);
  std::copy(d->qvel, d->qvel + l.nv, s + l.qvel());
  std::copy(d->qacc_warmstart, d->qacc_warmstart + l.nv, s + l.warmstart());
  std::copy(d->ctrl, d->ctrl + l.nu, s + l.ctrl());
}

const char* violation_name(Violation v) {
  switch (v) {
    case Violation::None: return "none";
    case Violation::JointLimit: return "joint limit";
    case Violation::OtherArm: return "other arm";
    case Violation::Table: return "table";
    case Violation::FellOff: return "fell off";
    case Violation::Tipped: return "tipped";
  }
  return "?";
}

Violation MujocoPropagator::violates(const mjData* d) const {
  const mjModel* m = scene_.model.get();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist >= 0) continue;
    const int a1 = robot_geom_arm_[c.geom1], a2 = robot_geom_arm_[c.geom2];
    if (a1 >= 0 && a2 >= 0 && a1 != a2) return Violation::OtherArm;
    if ((a1 >= 0 && is_table_geom_[c.geom2]) || (a2 >= 0 && is_table_geom_[c.geom1])) return Violation::Table;
  }
  const double cos_tipped = std::cos(options_.tipped_deg * M_PI / 180.0);
  for (int body : scene_.index.movable_body) {
    const mjtNum* q = d->qpos + m->jnt_qposadr[m->body_jntadr[body]];  // position (3), quaternion (4)
    if (q[2] < problem_.table.top_z) return Violation::FellOff;
    const double up = 1.0 - 2.0 * (q[4] * q[4] + q[5] * q[5]);       // z of the object's z axis
    if (up < cos_tipped) return Violation::Tipped;
  }
  return Violation::None;
}

void MujocoPropagator::propagate(const double* from, const double* qdot, double* to) {
  mjModel* m = scene_.model.get();
  mjData* d = data_.get();
  const StateLayout& l = layout_;
  restore(from, d);

  const sim::ResolvedArm& ra = robot_.arm[options_.arm];
  const long k0 = std::lround(from[StateLayout::kSteps]);
  const long k1 = k0 + options_.physics_steps_per_propagation;
  const double t0 = knot_time(k0), t1 = knot_time(k1), h = t1 - t0;
  double p0[7], p1[7];
  Violation why = Violation::None;
  for (int j = 0; j < 7; ++j) {
    p0[j] = from[StateLayout::kKnot + j];
    p1[j] = p0[j] + qdot[j] * h;
    const int jnt = ra.joint[j];
    if (m->jnt_limited[jnt] && (p1[j] < m->jnt_range[2 * jnt] || p1[j] > m->jnt_range[2 * jnt + 1]))
      why = Violation::JointLimit;
  }
  // The executor's piecewise-linear sampling (sim/trajectory_sampler.cpp) and physics step
  // (sim/executor.cpp), operation for operation, so a replayed plan matches to the bit.
  const double dt = m->opt.timestep;
  std::fill(qvel_ref_.begin(), qvel_ref_.end(), 0.0);
  for (long k = k0 + 1; k <= k1; ++k) {
    const double t = k * dt;
    const double s = (t - t0) / h;
    double setpoint[7];
    for (int j = 0; j < 7; ++j) {
      setpoint[j] = p0[j] + s * (p1[j] - p0[j]);
      qvel_ref_[ra.dof[j]] = (p1[j] - p0[j]) / h;
    }
    mj_step1(m, d);
    for (int dof : robot_.robot_dofs) {
      d->qfrc_applied[dof] = d->qfrc_bias[dof];
      d->qfrc_applied[dof] += m->dof_damping[dof] * qvel_ref_[dof];
    }
    for (int j = 0; j < 7; ++j) d->ctrl[ra.actuator[j]] = setpoint[j];
    mj_step2(m, d);
    if (why == Violation::None) why = violates(d);
  }
  ++propagations_;
  if (why != Violation::None) ++violations_[static_cast<int>(why)];
  // The TCP of the new positions, computed on a copy: mj_kinematics normalizes quaternions in qpos, which
  // would make the stored state differ from the uninterrupted rollout in the last bits.
  mjData* k = kinematics_.get();
  std::copy(d->qpos, d->qpos + l.nq, k->qpos);
  mj_kinematics(m, k);
  const int site = ra.tcp_site;
  std::copy(k->site_xpos + 3 * site, k->site_xpos + 3 * site + 3, d->site_xpos + 3 * site);
  std::copy(k->site_xmat + 9 * site, k->site_xmat + 9 * site + 9, d->site_xmat + 9 * site);
  store(d, k1, p1, why == Violation::None, to);
}

plan::PlanStep knots_to_trajectory(const MujocoPropagator& propagator, const std::vector<const double*>& states) {
  plan::PlanStep step;
  step.kind = plan::StepKind::Trajectory;
  step.arm = plan::plan_arm(geometry::arm_of(propagator.options().arm));
  for (const double* s : states) {
    step.times.push_back(propagator.knot_time(std::lround(s[StateLayout::kSteps])));
    step.positions.emplace_back(s + StateLayout::kKnot, s + StateLayout::kKnot + 7);
  }
  return step;
}

}  // namespace htamp::baselines
