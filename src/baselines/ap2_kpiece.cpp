#include "baselines/ap2_kpiece.h"

#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include <ompl/base/Goal.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "core/stopwatch.h"
#include "scene/grasps.h"
#include "scene/grasp_check.h"
#include "scene/collision_scene.h"
#include "geometry/ik.h"
#include "core/random.h"
#include "core/seed.h"
#include "sim/executor.h"
#include "plan/path_timing.h"
#include "plan/problem_hash.h"
#include "sim/verdict.h"

namespace htamp::baselines {

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

using Pose = scene::Pose;
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

const char* kArmName[2] = {"left", "right"};

double* values(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
const double* values(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
double* values(oc::Control* c) { return c->as<oc::RealVectorControlSpace::ControlType>()->values; }
const double* values(const oc::Control* c) { return c->as<oc::RealVectorControlSpace::ControlType>()->values; }

Pose tcp_pose(const double* s) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(s[StateLayout::kTcp], s[StateLayout::kTcp + 1], s[StateLayout::kTcp + 2]);
  p.linear() = Eigen::Map<const RowMat3>(s + StateLayout::kTcpMat);
  return p;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// Everything one Ap2 query shares: the propagator, the target's grasps where the target stands in a state,
// a scratch simulation for Jacobians and grasp tests, and the work spent.
class Ap2Search {
 public:
  // A grasp of the target with collision-free arm configurations (against the table and the other arm:
  // objects may be pushed) at the grasp and its pre-grasp, where the target stands at the start.
  struct ReachableGrasp {
    scene::Grasp grasp;
    geometry::ArmConfig at_pregrasp, at_grasp;
    int in_the_way = 0;  // other objects standing in the hand's way from pre-grasp to grasp at the start
  };

  Ap2Search(const scene::Problem& problem, const geometry::RobotModel& robot, const std::string& target,
            const Ap2Options& options)
      : problem_(problem), options_(options), propagator_(problem, options.propagator),
        scratch_(sim::make_data(propagator_.model())), random_(splitmix64(options.seed ^ 0x5eed)) {
    const scene::MovableObject* t = problem.find_movable(target);
    target_ = t;
    grasps_ = reachable_grasps(problem, robot, *t, options.propagator.arm, options.seed);
    const mjModel* m = propagator_.model();
    const int body = propagator_.scene().index.movable_body[t - problem.movable.data()];
    target_qpos_ = m->jnt_qposadr[m->body_jntadr[body]];
    const sim::ResolvedArm& ra = propagator_.robot().arm[options.propagator.arm];
    for (int dof : ra.dof) arm_dofs_.push_back(dof);
    jac_.resize(6 * m->nv);
  }

  // The target's grasps whose grasp and pre-grasp the arm reaches without touching the table or the other
  // arm, from the target's start pose (the steering's joint-space references).
  static std::vector<ReachableGrasp> reachable_grasps(const scene::Problem& problem, const geometry::RobotModel& robot,
                                                      const scene::MovableObject& target, int arm, uint64_t seed) {
    scene::Problem alone = problem;
    alone.movable = {target};
    scene::CollisionScene cs = scene::make_collision_scene(robot, alone);
    const geometry::Arm a = geometry::arm_of(arm);
    const geometry::IkSolver ik(robot, a);
    const std::vector<scene::Grasp> grasps = scene::object_grasps(problem, target);
    scene::ReachOptions ro;
    ro.seed = seed;
    const std::vector<scene::GraspReach> reach = scene::check_grasps(cs, ik, alone.movable[0], grasps, ro);
    std::vector<ReachableGrasp> out;
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      if (!reach[i].collision_free) continue;
      geometry::IkRequest req;
      req.target = target.pose * grasps[i].object_T_pregrasp();
      req.preferred = reach[i].q;
      req.max_attempts = ro.max_attempts;
      req.seed = seed + i;
      req.accept = [&](const geometry::ArmConfig& q) {
        cs.world.set_arm(a, q, grasps[i].opening);
        return !cs.world.robot_in_collision(collision::RobotQuery::only_arm(a));
      };
      const geometry::IkResult pre = ik.solve(req);
      if (!pre.ok()) continue;
      ReachableGrasp r{grasps[i], pre.solutions[0], reach[i].q, 0};
      // The hand sweeps a box about 72 x 69 mm across its approach axis; an object whose centre lies within
      // that half-size plus its own radius of the axis, between behind the pre-grasp and the grasp, is in
      // the way and must be pushed.
      const Pose grasp = target.pose * grasps[i].object_T_tcp;
      for (const scene::MovableObject& o : problem.movable) {
        if (o.name == target.name) continue;
        const Eigen::Vector3d local = grasp.inverse() * o.pose.translation();
        const double reach_of = 0.036 + 0.5 * o.size.head<2>().norm();
        if (std::abs(local.x()) < reach_of && std::abs(local.y()) < reach_of &&
            local.z() > -(grasps[i].pregrasp_distance + 0.06) && local.z() < 0.03)
          ++r.in_the_way;
      }
      out.push_back(r);
    }
    return out;
  }

  MujocoPropagator& propagator() { return propagator_; }
  const Ap2Options& options() const { return options_; }
  Random& random() { return random_; }
  long spent() const { return propagator_.propagations() + test_propagations_; }
  long grasp_tests() const { return grasp_tests_; }
  const std::vector<ReachableGrasp>& grasps() const { return grasps_; }

  // Where the TCP should go next from a state: the pre-grasp of the nearest grasp, or along that grasp's
  // approach axis once the TCP is in its corridor (laterally within the fingers' clearance of the axis).
  // `distance` (m, 0.05 m per rad of misalignment) is the goal distance KPIECE's bias follows.
  struct Aim {
    Pose tcp = Pose::Identity();    // the waypoint steered to
    Pose grasp = Pose::Identity();  // the grasp itself
    const ReachableGrasp* target = nullptr;
    double distance = std::numeric_limits<double>::infinity();
    bool at_grasp = false;
  };
  Aim aim(const double* s) const {
    const Pose tcp = tcp_pose(s);
    const double* q = s + StateLayout::kQpos + target_qpos_;
    Pose object = Pose::Identity();
    object.translation() = Eigen::Vector3d(q[0], q[1], q[2]);
    object.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
    Aim best;
    for (const ReachableGrasp& r : grasps_) {
      const scene::Grasp& g = r.grasp;
      const Pose grasp = object * g.object_T_tcp;
      const Eigen::Vector3d local = grasp.inverse() * tcp.translation();
      const double angle = angle_between(grasp.linear(), tcp.linear());
      const double clearance = std::max(0.004, g.opening - 0.5 * g.width);
      const bool corridor = local.head<2>().norm() < clearance && local.z() > -(g.pregrasp_distance + 0.02) &&
                            local.z() < 0.01 && angle < 0.35;
      Aim a;
      a.grasp = grasp;
      a.target = &r;
      if (corridor) {
        // A carrot on the axis 2 cm ahead: the lateral error closes while the TCP advances.
        a.tcp = grasp * Eigen::Translation3d(0, 0, std::min(0.0, local.z() + 0.02));
        a.at_grasp = true;
        a.distance = (tcp.translation() - grasp.translation()).norm() + 0.05 * angle;
      } else {
        a.tcp = object * g.object_T_pregrasp();
        a.distance = (tcp.translation() - a.tcp.translation()).norm() + 0.05 * angle + g.pregrasp_distance;
      }
      if (a.distance < best.distance) best = a;
    }
    return best;
  }

  bool near_grasp(const double* s) const {
    const Aim a = aim(s);
    if (!a.at_grasp) return false;
    const Pose tcp = tcp_pose(s);
    return (tcp.translation() - a.grasp.translation()).norm() < options_.grasp_position_tolerance &&
           angle_between(a.grasp.linear(), tcp.linear()) < options_.grasp_angle_tolerance;
  }

  // Joint velocities (rad/s) towards the aim, closing the error over the `duration` s the control is held
  // (so a grasp a few millimetres away is not overshot). Far from the pre-grasp: straight in joint space to
  // its collision-free configuration (Cartesian steering alone drives the forearm into the table). Near
  // it and along the approach: damped least squares on the TCP error, the arm's redundancy pulled
  // towards the aim's configuration. The error is taken from the servos' setpoint (the state's knot), not
  // the lagging arm: a control moves the setpoint, and steering from the arm's pose adds the lag.
  std::array<double, 7> steer(const double* s, const Aim& aim, double duration) {
    mjData* d = scratch_.get();
    propagator_.load(s, d);
    const sim::ResolvedArm& ra = propagator_.robot().arm[options_.propagator.arm];
    Eigen::Matrix<double, 7, 1> knot;
    for (int j = 0; j < 7; ++j) d->qpos[ra.qpos[j]] = knot(j) = s[StateLayout::kKnot + j];
    mj_kinematics(propagator_.model(), d);
    mj_comPos(propagator_.model(), d);
    const double horizon = std::max(duration, 0.3);
    const geometry::ArmConfig& ref = aim.at_grasp ? aim.target->at_grasp : aim.target->at_pregrasp;
    const Eigen::Matrix<double, 7, 1> to_ref = (ref - knot) / horizon;
    const int site = ra.tcp_site;
    const Eigen::Vector3d p(d->site_xpos + 3 * site);
    if (!aim.at_grasp && (aim.tcp.translation() - p).norm() > 0.03) {
      std::array<double, 7> out;
      for (int j = 0; j < 7; ++j) out[j] = to_ref(j);
      return out;
    }
    return towards(aim.tcp, horizon, 0.15, 0.8, &to_ref);
  }

  // The arm configuration `lift_height` above the state's TCP pose (same orientation).
  std::array<double, 7> lift_config(const double* s) {
    propagator_.load(s, scratch_.get());
    Pose goal = tcp_pose(s);
    goal.translation().z() += options_.lift_height;
    const mjModel* m = propagator_.model();
    mjData* d = scratch_.get();
    const sim::ResolvedArm& ra = propagator_.robot().arm[options_.propagator.arm];
    for (int it = 0; it < 40; ++it) {
      const std::array<double, 7> dq = towards(goal, 1.0, 1e9, 1e9);
      for (int j = 0; j < 7; ++j) {
        const int jnt = ra.joint[j];
        double v = d->qpos[ra.qpos[j]] + dq[j];
        if (m->jnt_limited[jnt]) v = std::clamp(v, m->jnt_range[2 * jnt], m->jnt_range[2 * jnt + 1]);
        d->qpos[ra.qpos[j]] = v;
      }
      mj_kinematics(m, d);
      mj_comPos(m, d);
    }
    std::array<double, 7> q;
    for (int j = 0; j < 7; ++j) q[j] = d->qpos[ra.qpos[j]];
    return q;
  }

  // The grasp test: from this state close the fingers on the target and lift; true when the physics says
  // the arm holds it (and nothing fell or tipped). Its simulated time counts against the budget.
  bool grasp_holds(const double* s) {
    ++grasp_tests_;
    const std::array<double, 7> lift = lift_config(s);
    mjModel* m = const_cast<mjModel*>(propagator_.model());  // the executor toggles weld flags (none here)
    mjData* d = scratch_.get();
    propagator_.load(s, d);
    const sim::ResolvedArm& ra = propagator_.robot().arm[options_.propagator.arm];
    std::vector<double> from(7);
    for (int j = 0; j < 7; ++j) from[j] = d->qpos[ra.qpos[j]];
    plan::HybridPlan plan;
    plan.steps = grasp_and_lift(from, lift);
    sim::ExecutionOptions exec;
    exec.settle_time = 0.3;
    const sim::ExecutionResult run = sim::Executor(m, d, propagator_.binding()).run(plan, exec);
    test_propagations_ += std::lround(std::ceil(run.sim_time / propagator_.propagation_duration()));
    const sim::Verdict v = sim::judge(problem_, m, d, propagator_.scene().index, propagator_.robot(),
                                      start_poses(), {target_->name}, ap2_thresholds());
    return v.success() && !run.diverged;
  }

  // Close on the target, lift along `from` -> `lift` in 1 s, hold.
  std::vector<plan::PlanStep> grasp_and_lift(const std::vector<double>& from, const std::array<double, 7>& lift) const {
    const int a = options_.propagator.arm;
    const plan::PlanArm arm = plan::plan_arm(geometry::arm_of(a));
    const std::string who = std::string(kArmName[a]) + " " + target_->name;
    std::vector<plan::PlanStep> steps;
    plan::PlanStep close = plan::gripper_step(arm, plan::GripperCommand::Close, std::nullopt, 0.6);
    close.object = target_->name;
    close.action = "(grasp " + who + ")";
    close.action_index = 1;
    steps.push_back(close);
    plan::PlanStep up;
    up.kind = plan::StepKind::Trajectory;
    up.arm = arm;
    up.object = target_->name;
    up.times = {0.0, 1.0};
    up.positions = {from, std::vector<double>(lift.begin(), lift.end())};
    up.action = "(lift " + who + ")";
    up.action_index = 2;
    steps.push_back(up);
    return steps;
  }

  const std::vector<sim::ObjectPose>& start_poses() {
    if (start_poses_.empty()) {
      mjData* d = scratch_.get();
      const std::vector<double> s0 = propagator_.start_state();
      propagator_.load(s0.data(), d);
      start_poses_ = sim::object_poses(d, propagator_.scene().index);
    }
    return start_poses_;
  }

  const scene::MovableObject& target() const { return *target_; }

 private:
  // One damped-least-squares velocity towards `goal` from the scratch data's kinematics: the Cartesian
  // error closed in `horizon` s, capped at `max_linear` m/s and `max_angular` rad/s, joints within bounds.
  std::array<double, 7> towards(const Pose& goal, double horizon, double max_linear, double max_angular,
                                const Eigen::Matrix<double, 7, 1>* null_space = nullptr) {
    const mjModel* m = propagator_.model();
    mjData* d = scratch_.get();
    const int site = propagator_.robot().arm[options_.propagator.arm].tcp_site;
    mj_jacSite(m, d, jac_.data(), jac_.data() + 3 * m->nv, site);
    Eigen::Matrix<double, 6, 7> J;
    for (int r = 0; r < 6; ++r)
      for (int j = 0; j < 7; ++j) J(r, j) = jac_[r * m->nv + arm_dofs_[j]];
    const Eigen::Vector3d p(d->site_xpos + 3 * site);
    const Eigen::Matrix3d R = Eigen::Map<const RowMat3>(d->site_xmat + 9 * site);
    Eigen::Vector3d v = (goal.translation() - p) / horizon;
    const Eigen::AngleAxisd err(goal.linear() * R.transpose());
    Eigen::Vector3d w = err.axis() * err.angle() / horizon;
    if (v.norm() > max_linear) v *= max_linear / v.norm();
    if (w.norm() > max_angular) w *= max_angular / w.norm();
    Eigen::Matrix<double, 6, 1> x;
    x << v, w;
    const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose() + 0.05 * 0.05 * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::Matrix<double, 7, 1> dq = J.transpose() * JJt.ldlt().solve(x);
    if (null_space) dq += *null_space - J.transpose() * JJt.ldlt().solve(J * *null_space);
    std::array<double, 7> out;
    for (int j = 0; j < 7; ++j) out[j] = dq(j);
    return out;
  }

  const scene::Problem& problem_;
  Ap2Options options_;
  MujocoPropagator propagator_;
  sim::DataPtr scratch_;
  Random random_;
  const scene::MovableObject* target_ = nullptr;
  std::vector<ReachableGrasp> grasps_;
  int target_qpos_ = 0;
  std::vector<int> arm_dofs_;
  std::vector<double> jac_;
  std::vector<sim::ObjectPose> start_poses_;
  long test_propagations_ = 0;
  long grasp_tests_ = 0;
};

class MujocoStatePropagator : public oc::StatePropagator {
 public:
  MujocoStatePropagator(const oc::SpaceInformationPtr& si, Ap2Search& search) : oc::StatePropagator(si), search_(search) {}
  void propagate(const ob::State* state, const oc::Control* control, double /*duration: one step*/,
                 ob::State* result) const override {
    search_.propagator().propagate(values(state), values(control), values(result));
  }

 private:
  Ap2Search& search_;
};

class ValidFlag : public ob::StateValidityChecker {
 public:
  explicit ValidFlag(const ob::SpaceInformationPtr& si) : ob::StateValidityChecker(si) {}
  bool isValid(const ob::State* s) const override { return values(s)[StateLayout::kValid] != 0.0; }
};

// KPIECE's grid: the gripper's (TCP) position.
class TcpProjection : public ob::ProjectionEvaluator {
 public:
  TcpProjection(const ob::StateSpace* space, double cell) : ob::ProjectionEvaluator(space), cell_(cell) {}
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override { cellSizes_.assign(3, cell_); }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> out) const override {
    for (int i = 0; i < 3; ++i) out[i] = values(s)[StateLayout::kTcp + i];
  }

 private:
  double cell_;
};

// Controls: uniform joint velocities, or (steer_fraction of them) the velocity towards the nearest grasp's
// next waypoint with Gaussian noise; held for a uniform number of propagation steps.
class SteeringControlSampler : public oc::ControlSampler {
 public:
  SteeringControlSampler(const oc::ControlSpace* space, Ap2Search& search) : oc::ControlSampler(space), search_(search) {}
  void sample(oc::Control* c) override {
    const double vmax = search_.options().max_joint_speed;
    for (int j = 0; j < 7; ++j) values(c)[j] = search_.random().uniform(-vmax, vmax);
  }
  void sample(oc::Control* c, const ob::State* s) override { sampleNext(c, nullptr, s); }
  void sampleNext(oc::Control* c, const oc::Control*) override { sample(c); }
  // A steering control picks its own duration first and closes the error over it; its noise is a share of
  // its own largest joint speed, so it shrinks as the aim comes near and the last millimetres can be closed.
  void sampleNext(oc::Control* c, const oc::Control*, const ob::State* s) override {
    if (!search_.random().chance(search_.options().steer_fraction)) return sample(c);
    const Ap2Options& o = search_.options();
    const double vmax = o.max_joint_speed;
    steps_ = search_.random().integer(o.min_control_steps, o.max_control_steps);
    const Ap2Search::Aim aim = search_.aim(values(s));
    std::array<double, 7> dq = search_.steer(values(s), aim, steps_ * search_.propagator().propagation_duration());
    double peak = 0;
    for (double v : dq) peak = std::max(peak, std::abs(v));
    const double scale = peak > vmax ? vmax / peak : 1.0;
    const double noise = o.steer_noise * std::min(vmax, peak);
    for (int j = 0; j < 7; ++j) values(c)[j] = std::clamp(scale * dq[j] + noise * gaussian(), -vmax, vmax);
  }
  unsigned int sampleStepCount(unsigned int lo, unsigned int hi) override {
    if (steps_ > 0) return static_cast<unsigned int>(std::exchange(steps_, 0));
    return static_cast<unsigned int>(search_.random().integer(static_cast<int>(lo), static_cast<int>(hi)));
  }

 private:
  double gaussian() {  // Box-Muller on the portable uniform source
    const double u = 1.0 - search_.random().unit(), v = search_.random().unit();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
  }
  Ap2Search& search_;
  int steps_ = 0;  // the duration the last steering control chose, handed to sampleStepCount
};

// The goal: near a grasp of the target, and closing and lifting from there holds it in physics.
class GraspGoal : public ob::Goal {
 public:
  GraspGoal(const ob::SpaceInformationPtr& si, Ap2Search& search) : ob::Goal(si), search_(search) {}
  double best() const { return best_; }  // least goal distance of a valid state seen (m)
  bool isSatisfied(const ob::State* s) const override {
    double d;
    return isSatisfied(s, &d);
  }
  bool isSatisfied(const ob::State* s, double* distance) const override {
    const double* v = values(s);
    *distance = search_.aim(v).distance;
    if (v[StateLayout::kValid] != 0.0) best_ = std::min(best_, *distance);
    return v[StateLayout::kValid] != 0.0 && search_.near_grasp(v) && search_.grasp_holds(v);
  }

 private:
  Ap2Search& search_;
  mutable double best_ = std::numeric_limits<double>::infinity();
};

class SeededKpiece : public oc::KPIECE1 {
 public:
  SeededKpiece(const oc::SpaceInformationPtr& si, uint64_t seed) : oc::KPIECE1(si) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(splitmix64(seed)));
  }
};

}  // namespace

sim::VerdictThresholds ap2_thresholds() {
  sim::VerdictThresholds t;
  t.moved = std::numeric_limits<double>::infinity();
  return t;
}

std::string grasp_target(const scene::Problem& problem, std::string& why) {
  if (problem.goal.size() != 1 || problem.goal[0].predicate != scene::Literal::Predicate::Holding ||
      problem.goal[0].negated) {
    why = "Ap2 plans grasps of one target: the goal must be a single (holding ARM X)";
    return "";
  }
  return problem.goal[0].args.at(1);
}

Ap2Result solve_ap2(const scene::Problem& problem, const geometry::RobotModel& robot, const Ap2Options& options_in) {
  const Stopwatch watch;
  Ap2Result result;
  const std::string target = grasp_target(problem, result.message);
  if (target.empty()) {
    result.status = Ap2Result::Status::NotApplicable;
    return result;
  }
  Ap2Options options = options_in;
  const std::string& arm_arg = problem.goal[0].args.at(0);
  int arm = options.arm;
  if (arm_arg == "left") arm = 0;
  if (arm_arg == "right") arm = 1;
  if (arm < 0) arm = problem.find_movable(target)->pose.translation().y() > 0 ? 0 : 1;
  options.propagator.arm = arm;
  result.arm = arm;

  Ap2Search search(problem, robot, target, options);
  result.reachable_grasps = static_cast<int>(search.grasps().size());
  for (const auto& g : search.grasps())
    if (result.least_in_the_way < 0 || g.in_the_way < result.least_in_the_way) result.least_in_the_way = g.in_the_way;
  if (search.grasps().empty()) {
    result.status = Ap2Result::Status::NoPlan;
    result.message = "the target has no grasp the arm reaches (grasp and pre-grasp, against the table and the other arm)";
    return result;
  }
  MujocoPropagator& prop = search.propagator();
  const int dim = prop.layout().size();

  auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
  space->setBounds(-1e9, 1e9);  // a state is a simulation: validity, not bounds, says what is allowed
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 7);
  {
    ob::RealVectorBounds b(7);
    b.setLow(-options.max_joint_speed);
    b.setHigh(options.max_joint_speed);
    cspace->setBounds(b);
  }
  cspace->setControlSamplerAllocator(
      [&search](const oc::ControlSpace* cs) { return std::make_shared<SteeringControlSampler>(cs, search); });
  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  si->setStateValidityChecker(std::make_shared<ValidFlag>(si));
  si->setStatePropagator(std::make_shared<MujocoStatePropagator>(si, search));
  si->setPropagationStepSize(prop.propagation_duration());
  si->setMinMaxControlDuration(options.min_control_steps, options.max_control_steps);
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  const std::vector<double> s0 = prop.start_state();
  std::copy(s0.begin(), s0.end(), values(start.get()));
  pdef->addStartState(start);
  auto goal = std::make_shared<GraspGoal>(si, search);
  pdef->setGoal(goal);

  SeededKpiece planner(si, options.seed);
  planner.setGoalBias(options.goal_bias);
  // Set on the planner: the state space's setup registers a random linear projection as its default.
  planner.setProjectionEvaluator(std::make_shared<TcpProjection>(space.get(), options.cell_size));
  planner.setProblemDefinition(pdef);
  planner.setup();
  bool timed_out = false;
  const ob::PlannerTerminationCondition ptc([&] {
    if (search.spent() >= options.max_propagations) return true;
    const double elapsed = watch.seconds();
    timed_out = options.timeout > 0 && elapsed > options.timeout;
    return timed_out;
  });
  const ob::PlannerStatus status = planner.solve(ptc);
  ob::PlannerData data(si);
  planner.getPlannerData(data);
  result.tree_motions = static_cast<long>(data.numVertices());
  result.grasp_tests = search.grasp_tests();
  result.best_goal_distance = goal->best();
  result.violations = prop.violations();
  const long tree_propagations = prop.propagations();

  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    // Re-propagate the path step by step: the plan's knots are every propagation boundary.
    auto& path = static_cast<oc::PathControl&>(*pdef->getSolutionPath());
    std::vector<std::vector<double>> knots{s0};
    for (std::size_t i = 0; i < path.getControlCount(); ++i) {
      const long n = std::lround(path.getControlDuration(i) / prop.propagation_duration());
      for (long k = 0; k < n; ++k) {
        std::vector<double> next(dim);
        prop.propagate(knots.back().data(), values(path.getControl(i)), next.data());
        knots.push_back(std::move(next));
      }
    }
    std::vector<const double*> rows;
    for (const auto& k : knots) rows.push_back(k.data());
    plan::PlanStep reach = knots_to_trajectory(prop, rows);
    reach.action = "(push-reach " + std::string(kArmName[arm]) + " " + target + ")";
    reach.action_index = 0;
    result.reach_time = reach.end_time();
    const mjModel* m = prop.model();
    for (std::size_t i = 0; i < problem.movable.size(); ++i) {
      const int adr = StateLayout::kQpos + m->jnt_qposadr[m->body_jntadr[prop.scene().index.movable_body[i]]];
      const Eigen::Vector3d from(s0[adr], s0[adr + 1], s0[adr + 2]);
      const Eigen::Vector3d to(knots.back()[adr], knots.back()[adr + 1], knots.back()[adr + 2]);
      if (problem.movable[i].name != target && (to - from).norm() > 0.02) ++result.objects_pushed;
    }
    const std::vector<double> last(knots.back().begin() + StateLayout::kKnot,
                                   knots.back().begin() + StateLayout::kKnot + 7);
    result.hybrid.problem = {problem.name, plan::problem_hash(problem)};
    result.hybrid.initial = prop.plan_initial();
    result.hybrid.steps.push_back(reach);
    for (plan::PlanStep& s : search.grasp_and_lift(last, search.lift_config(knots.back().data())))
      result.hybrid.steps.push_back(std::move(s));
    plan::PlanStep hold;
    hold.kind = plan::StepKind::Wait;
    hold.duration = 0.3;
    hold.action = result.hybrid.steps.back().action;
    hold.action_index = 2;
    result.hybrid.steps.push_back(hold);
    for (const plan::PlanStep& s : result.hybrid.steps)
      if (result.plan.empty() || result.plan.back() != s.action) result.plan.push_back(s.action);
    result.status = Ap2Result::Status::Solved;
  } else {
    result.status = timed_out ? Ap2Result::Status::Timeout : Ap2Result::Status::NoPlan;
    result.message = timed_out ? "time-out (safety valve) before a grasp was found"
                               : "budget of " + std::to_string(options.max_propagations) +
                                     " propagations spent without a grasp that holds";
  }
  result.propagations = search.spent() - (prop.propagations() - tree_propagations);
  result.planning_time = watch.seconds();
  result.propagations_per_second = result.planning_time > 0 ? result.propagations / result.planning_time : 0;
  return result;
}

}  // namespace htamp::baselines
