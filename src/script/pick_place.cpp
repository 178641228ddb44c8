#include "script/pick_place.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/random.h"
#include "geometry/ik.h"
#include "geometry/yumi_constants.h"
#include "scene/grasps.h"
#include "plan/path_timing.h"
#include "plan/problem_hash.h"

namespace htamp::script {
namespace {

using geometry::Arm;
using geometry::ArmConfig;
using geometry::Pose;

std::vector<double> row(const ArmConfig& q) { return std::vector<double>(q.data(), q.data() + q.size()); }

ArmConfig home_of(Arm arm) {
  const auto& h = arm == Arm::Left ? geometry::yumi::kHomeLeft : geometry::yumi::kHomeRight;
  ArmConfig q;
  for (int k = 0; k < geometry::kArmDof; ++k) q[k] = h[k];
  return q;
}

ArmConfig start_of(const scene::Problem& p, Arm arm) {
  const auto& s = arm == Arm::Left ? p.start.left : p.start.right;
  ArmConfig q;
  for (int k = 0; k < geometry::kArmDof; ++k) q[k] = s[k];
  return q;
}

// IK along the straight TCP line from `from` to `to` (same orientation, interpolated), each waypoint seeded
// by the previous solution so the arm does not flip between branches.
std::optional<std::vector<ArmConfig>> cartesian_line(const geometry::IkSolver& ik, const ArmConfig& q_from,
                                                     const Pose& from, const Pose& to, double step, uint64_t seed) {
  const double length = (to.translation() - from.translation()).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  const Eigen::Quaterniond qa(from.linear()), qb(to.linear());
  std::vector<ArmConfig> out{q_from};
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    Pose target = Pose::Identity();
    target.linear() = qa.slerp(s, qb).toRotationMatrix();
    target.translation() = (1 - s) * from.translation() + s * to.translation();
    geometry::IkRequest req;
    req.target = target;
    req.preferred = out.back();
    req.max_attempts = 4;
    req.seed = seed + i;
    const geometry::IkResult r = ik.solve(req);
    if (!r.ok()) return std::nullopt;
    // A jump means the solver found another branch: the line is not followed continuously.
    if ((r.solutions.front() - out.back()).cwiseAbs().maxCoeff() > 0.25) return std::nullopt;
    out.push_back(r.solutions.front());
  }
  return out;
}

std::optional<ArmConfig> solve_ik(const geometry::IkSolver& ik, const Pose& target, const ArmConfig& preferred,
                                  uint64_t seed) {
  geometry::IkRequest req;
  req.target = target;
  req.preferred = preferred;
  req.max_solutions = 4;
  req.max_attempts = 64;
  req.seed = seed;
  const geometry::IkResult r = ik.solve(req);
  if (!r.ok()) return std::nullopt;
  return r.solutions.front();  // closest to the preferred configuration
}

plan::PlanStep labelled(plan::PlanStep s, const std::string& action, int index, const std::string& object) {
  s.action = action;
  s.action_index = index;
  s.object = object;
  return s;
}

}  // namespace

PickPlaceScene make_pick_place_scene(uint64_t seed) {
  Random rng(seed * 0x9E3779B97F4A7C15ull + 12345);
  PickPlaceScene s;
  scene::Problem& p = s.problem;
  p.name = "pick_place_s" + std::to_string(seed);
  p.description = "Scripted pick-and-place: the right arm moves box a into region goal; b stands by.";
  p.table = scene::Table{};  // the model's table (geometry/yumi_constants.h)
  const double top = p.table.top_z;

  scene::MovableObject a;
  a.name = "a";
  a.size = Eigen::Vector3d(0.035, 0.035, 0.07);
  a.mass = 0.1;
  a.color = {0.85f, 0.15f, 0.15f, 1.0f};
  const double x = rng.uniform(0.33, 0.45), y = rng.uniform(-0.27, -0.14), yaw = rng.uniform(-0.6, 0.6);
  a.pose = Pose::Identity();
  a.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  a.pose.translation() = Eigen::Vector3d(x, y, top + 0.5 * a.size.z());
  p.movable.push_back(a);

  scene::MovableObject b;
  b.name = "b";
  b.shape = scene::ShapeKind::Cylinder;
  b.size = Eigen::Vector3d(0.04, 0.04, 0.08);
  b.mass = 0.1;
  b.color = {0.2f, 0.35f, 0.85f, 1.0f};
  b.pose = Pose::Identity();
  b.pose.translation() = Eigen::Vector3d(rng.uniform(0.35, 0.5), rng.uniform(0.22, 0.3), top + 0.04);
  p.movable.push_back(b);

  scene::Region goal;
  goal.name = "goal";
  goal.pose = Pose::Identity();
  goal.pose.translation() = Eigen::Vector3d(0.40, 0.02, top);
  goal.size = Eigen::Vector2d(0.12, 0.12);
  p.regions.push_back(goal);

  scene::Literal lit;
  lit.predicate = scene::Literal::Predicate::OnRegion;
  lit.args = {"a", "goal"};
  p.goal.push_back(lit);
  s.arm = Arm::Right;
  return s;
}

PickPlaceScript script_pick_place(const scene::Problem& problem, const std::string& object_name,
                                  const std::string& region_name, Arm arm, const geometry::RobotModel& robot,
                                  const PickPlaceOptions& o) {
  PickPlaceScript out;
  const scene::MovableObject* object = problem.find_movable(object_name);
  const scene::Region* region = problem.find_region(region_name);
  if (!object) throw InputError("pick-place: unknown object '" + object_name + "'");
  if (!region) throw InputError("pick-place: unknown region '" + region_name + "'");

  const geometry::IkSolver ik(robot, arm);
  const ArmConfig q_start = start_of(problem, arm), q_home = home_of(arm);
  const plan::PlanArm parm = plan::plan_arm(arm);
  const std::string an = geometry::arm_name(arm);

  // The object keeps its yaw and is put down at the region's centre: a pure translation, so the hand's
  // orientation is the same at pick and place.
  Pose place = object->pose;
  place.translation() = region->pose.translation() + Eigen::Vector3d(0, 0, 0.5 * object->height() + o.place_clearance);
  const Eigen::Vector3d up(0, 0, o.lift);

  // Try the top grasps, those the arm reaches closest to its home posture first.
  struct Candidate {
    scene::Grasp grasp;
    ArmConfig pre;
    double cost;
  };
  std::vector<Candidate> candidates;
  scene::GraspPolicy policy;
  policy.top = true;
  policy.side = false;
  for (const scene::Grasp& g : scene::object_grasps(*object, policy)) {
    auto pre = solve_ik(ik, object->pose * g.object_T_pregrasp(), q_home, o.seed);
    if (pre) candidates.push_back({g, *pre, (*pre - q_home).norm()});
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });

  auto free_motion = [&](const ArmConfig& from, const ArmConfig& to, bool via_home) -> std::optional<std::vector<ArmConfig>> {
    if (o.motion_planner) return o.motion_planner->plan(arm, from, to);
    if (via_home) return std::vector<ArmConfig>{from, q_home, to};
    return std::vector<ArmConfig>{from, to};
  };

  // A candidate given up after the planner's world saw the object carried or put down: the object is put
  // back where it stands (and out of the hand) before the next candidate plans around it.
  auto restore_object = [&] {
    if (o.motion_planner) o.motion_planner->object_placed(object_name, object->pose);
  };
  for (const Candidate& c : candidates) {
    const Pose grasp_tcp = object->pose * c.grasp.object_T_tcp;
    const Pose pre_tcp = object->pose * c.grasp.object_T_pregrasp();
    const Pose place_tcp = place * c.grasp.object_T_tcp;
    Pose lift_tcp = grasp_tcp, above_place_tcp = place_tcp, retreat_tcp = place * c.grasp.object_T_pregrasp();
    lift_tcp.translation() += up;
    above_place_tcp.translation() += up;

    auto approach = cartesian_line(ik, c.pre, pre_tcp, grasp_tcp, o.cartesian_step, o.seed + 100);
    if (!approach) continue;
    auto lift = cartesian_line(ik, approach->back(), grasp_tcp, lift_tcp, o.cartesian_step, o.seed + 200);
    if (!lift) continue;
    auto above_place = solve_ik(ik, above_place_tcp, lift->back(), o.seed + 300);
    if (!above_place) continue;
    auto descend = cartesian_line(ik, *above_place, above_place_tcp, place_tcp, o.cartesian_step, o.seed + 400);
    if (!descend) continue;
    auto retreat = cartesian_line(ik, descend->back(), place_tcp, retreat_tcp, o.cartesian_step, o.seed + 500);
    if (!retreat) continue;
    auto to_pre = free_motion(q_start, c.pre, true);
    if (!to_pre) continue;
    std::optional<std::vector<ArmConfig>> transfer;
    if (o.motion_planner)
      transfer = o.motion_planner->plan_holding(arm, lift->back(), *above_place, object_name,
                                                c.grasp.object_T_tcp.inverse());
    else
      transfer = std::vector<ArmConfig>{lift->back(), *above_place};
    if (!transfer) {
      restore_object();
      continue;
    }
    if (o.motion_planner) o.motion_planner->object_placed(object_name, place);
    auto home = free_motion(retreat->back(), q_home, false);
    if (!home) {
      restore_object();
      continue;
    }

    plan::HybridPlan& plan = out.plan;
    plan.problem = {problem.name, plan::problem_hash(problem)};
    plan.initial.arm[geometry::arm_index(arm)] = row(q_start);
    plan::PathTimingLimits fast, slow;
    fast.max_joint_speed = o.free_joint_speed;
    slow.max_joint_speed = o.slow_joint_speed;
    const std::string move1 = "(move " + an + " q0 q_pre)";
    const std::string pick = "(pick-up " + an + " " + object_name + " q_grasp p0)";
    const std::string carry = "(move-holding " + an + " " + object_name + " q_grasp q_place p0 p1)";
    const std::string put = "(put-down " + an + " " + object_name + " q_place p1)";
    const std::string move2 = "(move " + an + " q_place q_home)";
    plan.steps.push_back(labelled(plan::gripper_step(parm, plan::GripperCommand::Open, c.grasp.opening, 0.4), move1, 0, ""));
    plan.steps.push_back(labelled(plan::timed_path(arm, *to_pre, fast), move1, 0, ""));
    plan.steps.push_back(labelled(plan::timed_path(arm, *approach, slow), pick, 1, ""));
    plan.steps.push_back(labelled(plan::gripper_step(parm, plan::GripperCommand::Close, std::nullopt, 0.6), pick, 1, object_name));
    plan.steps.push_back(labelled(plan::timed_path(arm, *lift, slow), carry, 2, object_name));
    plan.steps.push_back(labelled(plan::timed_path(arm, *transfer, fast), carry, 2, object_name));
    plan.steps.push_back(labelled(plan::timed_path(arm, *descend, slow), carry, 2, object_name));
    plan.steps.push_back(labelled(plan::gripper_step(parm, plan::GripperCommand::Open, c.grasp.opening, 0.5), put, 3, object_name));
    plan.steps.push_back(labelled(plan::timed_path(arm, *retreat, slow), move2, 4, ""));
    plan.steps.push_back(labelled(plan::timed_path(arm, *home, fast), move2, 4, ""));
    out.ok = true;
    out.grasp = c.grasp.name;
    return out;
  }
  out.message = candidates.empty() ? "no top grasp of " + object_name + " is reachable"
                                    : "no grasp of " + object_name + " gives a feasible pick-and-place";
  return out;
}

}  // namespace htamp::script
