#include "tamp/lazy_motion.h"

#include <set>
#include <cstdio>
#include <cstdlib>

#include "core/stopwatch.h"
#include "plan/path_timing.h"
#include "plan/problem_hash.h"
#include "task/successor.h"
#include "tamp/relaxed_geometric_reasoning.h"

namespace htamp::tamp {

namespace {

using geometry::arm_of;
using geometry::Arm;
using reasoning::ArmConfig;

constexpr int kMoveGraspTries = 4;  // free grasps tried for a Move before it is refused
constexpr int kSlotResamples = 3;   // new placements tried for a MoveHolding before it is refused
plan::PlanStep trajectory(int arm, const std::vector<ArmConfig>& path, double speed, const std::string& label,
                         const std::string& object) {
  plan::PathTimingLimits limits;
  limits.max_joint_speed = speed;
  plan::PlanStep s = plan::timed_path(arm_of(arm), path, limits);
  s.action = label;
  s.object = object;
  return s;
}

plan::PlanStep gripper(int arm, plan::GripperCommand cmd, std::optional<double> opening, double duration,
                      const std::string& label, const std::string& object) {
  plan::PlanStep s = plan::gripper_step(plan::plan_arm(arm_of(arm)), cmd, opening, duration);
  s.action = label;
  s.object = object;
  return s;
}

}  // namespace

LazyMotionValidator::LazyMotionValidator(HtampContext& context, const geometry::RobotModel& robot,
                                         const task::State& initial, const MotionSettings& settings)
    : ctx_(context), settings_(settings), scene_(scene::make_collision_scene(robot, context.problem, reasoning::shrunk(settings.object_shrink))) {
  Realized r;
  r.world = reasoning::initial_world(context.problem);
  ctx_.realized[ctx_.geometry.key(initial)] = r;
}

const std::vector<plan::PlanStep>* LazyMotionValidator::steps(const task::State& from, task::ActionId action) const {
  auto it = steps_.find({ctx_.geometry.key(from), action});
  return it == steps_.end() ? nullptr : &it->second;
}

void LazyMotionValidator::prepare_scene(const Realized& r) {
  reasoning::apply_world(r.world, ctx_.problem, scene_);
  for (int a = 0; a < 2; ++a) {
    const Arm arm = arm_of(a);
    if (r.held[a] >= 0) {
      const scene::Grasp& g = ctx_.reasoner.grasps(r.held[a])[r.held_grasp[a]];
      scene_.world.set_arm(arm, r.world.arm[a], 0.5 * g.width);
      const collision::ObjectId id = scene_.id(ctx_.problem.movable[r.held[a]].name);
      scene_.world.set_object_pose(id, scene_.world.tcp_pose(arm) * g.object_T_tcp.inverse());
      scene_.world.attach(id, arm, g.object_T_tcp.inverse());
    } else if (r.pending_grasp[a] >= 0) {
      scene_.world.set_arm(arm, r.world.arm[a], geometry::yumi::kFingerStroke);
    } else {
      scene_.world.set_arm(arm, r.world.arm[a], geometry::yumi::kHomeGripper);
    }
  }
}

std::optional<std::vector<ArmConfig>> LazyMotionValidator::plan_free(const Realized& r, int arm, const ArmConfig& goal,
                                                                     std::vector<std::string>& blockers,
                                                                     bool& robot_blocked) {
  // The same query in the same world has the same answer: ask once.
  WorldView key_world = r.world;
  RrtKey key{arm, key_world.key(), {}, {}, {r.held[0], r.held[1], r.held_grasp[0], r.held_grasp[1]}};
  for (int k = 0; k < geometry::kArmDof; ++k) {
    key.start[k] = std::llround(r.world.arm[arm][k] * 1e4);
    key.goal[k] = std::llround(goal[k] * 1e4);
  }
  auto hit = rrt_cache_.find(key);
  if (hit != rrt_cache_.end()) {
    blockers = hit->second.blockers;
    robot_blocked = hit->second.robot;
    return hit->second.path;
  }
  auto answer = plan_free_uncached(r, arm, goal, blockers, robot_blocked);
  rrt_cache_[key] = RrtAnswer{answer, blockers, robot_blocked};
  return answer;
}

std::optional<std::vector<ArmConfig>> LazyMotionValidator::plan_free_uncached(const Realized& r, int arm,
                                                                              const ArmConfig& goal,
                                                                              std::vector<std::string>& blockers,
                                                                              bool& robot_blocked) {
  prepare_scene(r);
  motion::MotionQuery q;
  q.arm = arm_of(arm);
  q.start = r.world.arm[arm];
  q.goal = goal;
  q.time_budget = settings_.time_budget;
  const auto plan = [&](const motion::MotionPlannerOptions& options, unsigned iterations) {
    motion::ArmMotionPlanner planner(scene_.world, options);
    q.iteration_budget = iterations;
    q.seed = settings_.seed * 7919 + static_cast<uint64_t>(stats_.rrt_queries);
    ++stats_.rrt_queries;
    const Stopwatch rrt;
    motion::MotionPlan p = planner.plan(q);
    stats_.rrt_seconds += rrt.seconds();
    stats_.rrt_iterations += p.stats.iterations;
    return p;
  };
  const motion::MotionPlannerOptions standard;
  if (r.held[arm] >= 0 && settings_.held_clearance > standard.clearance) {
    motion::MotionPlannerOptions roomy = standard;
    roomy.clearance = settings_.held_clearance;
    const motion::MotionPlan p = plan(roomy, settings_.iteration_budget / 4);
    if (p.ok()) return p.path;
  }
  const motion::MotionPlan p = plan(standard, settings_.iteration_budget);
  if (p.ok()) return p.path;
  ++stats_.rrt_failures;
  if (ctx_.log)
    std::fprintf(ctx_.log, "  rrt %s: %s\n", motion::motion_status_name(p.status), p.message.c_str());
  robot_blocked = p.robot_hits > 0 || p.endpoint_report.robot;
  // An endpoint in collision names exactly what it touches; a search that ran out of time only hints at
  // what was in the way: its most hit movable object, if any.
  for (const std::string& n : motion::blocking_names(scene_.world, p)) {
    if (ctx_.reasoner.object_index(n) < 0) continue;
    blockers.push_back(n);
    if (!p.endpoint_report.collision) break;
  }
  return std::nullopt;
}

bool LazyMotionValidator::held_goal(int object) const {
  for (const scene::Literal& l : ctx_.problem.goal)
    if (l.predicate == scene::Literal::Predicate::Holding && l.args.at(1) == ctx_.problem.movable[object].name) return true;
  return false;
}

LazyMotionValidator::Outcome LazyMotionValidator::realize(const Realized& r, const ActionRef& a, const std::string& label) {
  Outcome out;
  out.next = r;
  switch (a.kind) {
    case ActionRef::Kind::Move:
      out.ok = realize_move(r, a, label, out);
      break;
    case ActionRef::Kind::Retreat:
      out.ok = realize_retreat(r, a, label, out);
      break;
    case ActionRef::Kind::Pickup:
      out.ok = realize_pickup(r, a, label, out);
      break;
    case ActionRef::Kind::MoveHolding:
      out.ok = realize_move_holding(r, a, label, out);
      break;
    case ActionRef::Kind::PutDown:
      out.ok = realize_put_down(r, a, label, out);
      break;
    case ActionRef::Kind::Other:
      out.ok = true;
      break;
  }
  return out;
}

void LazyMotionValidator::crit_or_unreach(const std::vector<std::string>& blockers, int arm, int object, int slot,
                                          Outcome& out) const {
  const TaskGeometry& g = ctx_.geometry;
  for (const std::string& b : blockers) {
    const int bo = ctx_.reasoner.object_index(b);
    if (bo != object) out.facts.push_back(g.iscrit(bo, object, slot, arm));
  }
  if (out.facts.empty()) out.facts.push_back(g.unreach(arm, object, slot));
}

bool LazyMotionValidator::other_arm_in_the_way(const WorldView& w, Arm arm, int object, const Pose& at,
                                               const std::vector<int>& grasps) {
  if (reasoning::other_arm_home(w, arm)) return false;
  const WorldView home = reasoning::with_other_arm_home(w, arm);
  for (int gi : grasps) {
    const reasoning::PickMotion& pm = ctx_.reasoner.pick(home, arm, object, at, gi);
    if (pm.kinematic && !pm.contacts.hard) return true;
  }
  return false;
}

std::vector<int> LazyMotionValidator::move_grasp_order(const WorldView& w, const ActionRef& a, const Pose& at) {
  const TaskGeometry& g = ctx_.geometry;
  reasoning::Reasoner& rs = ctx_.reasoner;
  const Arm arm = arm_of(a.arm);
  // Grasps that also put the object down at one of its other sampled slots first — the heuristic's
  // carrying grasp before the others — then the rest.
  const bool goal_object = held_goal(a.object);
  const int n_slots = static_cast<int>(g.symbolic().objects[a.object].slots.size());
  auto places = [&](int gi) {
    if (!rs.pick(w, arm, a.object, at, gi).free()) return false;
    for (int k = 0; k < n_slots; ++k) {
      const std::optional<Pose> p = ctx_.slots.pose(a.object, k);
      if (k != a.to_slot && p && rs.place(w, arm, a.object, *p, gi).free()) return true;
    }
    return false;
  };
  std::vector<int> order, later;
  auto tg = ctx_.transfer_grasp.find({a.object, a.to_slot, a.arm});
  const int known = tg == ctx_.transfer_grasp.end() ? -1 : tg->second;
  if (known >= 0) (goal_object || places(known) ? order : later).push_back(known);
  for (int gi : reasoning::candidate_grasps(arm, at, rs.grasps(a.object), rs.params().max_grasps))
    if (gi != known) (places(gi) ? order : later).push_back(gi);
  if (order.empty() && !goal_object && g.symbolic().objects[a.object].slots[a.to_slot].kind != Slot::Kind::Goal) {
    // None places where the object's slots are: a grasp that also puts it down at an away slot not
    // sampled so far (the pick commits the grasp).
    for (int k = 0; k < n_slots && order.empty(); ++k) {
      if (k == a.to_slot || ctx_.slots.pose(a.object, k) ||
          g.symbolic().objects[a.object].slots[k].kind != Slot::Kind::Away)
        continue;
      const int gi = sample_slot(ctx_, w, a.arm, a.object, k, at, std::nullopt);
      if (gi >= 0) order.push_back(gi);
    }
  }
  // A grasp that places nowhere is tried only when none is known to place: once picked with it, the
  // object could not be put down (the search would walk into a dead end).
  if (order.empty() || goal_object) order.insert(order.end(), later.begin(), later.end());
  return order;
}

bool LazyMotionValidator::realize_move(const Realized& r, const ActionRef& a, const std::string& label, Outcome& out) {
  const TaskGeometry& g = ctx_.geometry;
  reasoning::Reasoner& rs = ctx_.reasoner;
  const Arm arm = arm_of(a.arm);
  const std::optional<Pose> at = ctx_.slots.pose(a.object, a.to_slot);
  if (!at) {
    out.facts.push_back(g.unreach(a.arm, a.object, a.to_slot));
    return false;
  }
  WorldView w = r.world;
  w.poses[a.object] = *at;
  w.present[a.object] = true;
  const std::vector<int> order = move_grasp_order(w, a, *at);
  int grasp = -1, tried = 0;
  std::optional<std::vector<ArmConfig>> path;
  std::set<std::string> blockers;
  bool robot = false, robot_hit = false;
  for (int gi : order) {
    const reasoning::PickMotion& pm = rs.pick(w, arm, a.object, *at, gi);
    if (!pm.kinematic || pm.contacts.hard) continue;
    if (!pm.free()) {
      if (tried == 0) blockers.insert(pm.contacts.movable.begin(), pm.contacts.movable.end());
      continue;
    }
    if (++tried > kMoveGraspTries) break;
    std::vector<std::string> b;
    path = plan_free(r, a.arm, pm.pregrasp, b, robot);
    if (path) {
      grasp = gi;
      break;
    }
    if (tried == 1) blockers = {b.begin(), b.end()};
    robot_hit = robot_hit || robot;
  }
  if (!path) {
    // Only the other arm where it stands now in the way (of the grasps or of the motion): refused, not learned.
    if (blockers.empty() && !reasoning::other_arm_home(w, arm) &&
        (robot_hit || other_arm_in_the_way(w, arm, a.object, *at, order)))
      return false;
    crit_or_unreach({blockers.begin(), blockers.end()}, a.arm, a.object, a.to_slot, out);
    return false;
  }
  const reasoning::PickMotion& pm = rs.pick(w, arm, a.object, *at, grasp);
  const scene::Grasp& gr = rs.grasps(a.object)[grasp];
  // The motion was planned with the fingers as at home: they open for the approach at the pre-grasp.
  out.steps.push_back(trajectory(a.arm, *path, settings_.free_joint_speed, label, ""));
  out.steps.push_back(gripper(a.arm, plan::GripperCommand::Open,
                              ctx_.slots.rules().pick_opening(a.object, a.to_slot, reasoning::approach_opening(gr, rs.params())),
                              0.4, label, ""));
  out.next.world.arm[a.arm] = pm.pregrasp;
  out.next.pending_grasp[a.arm] = grasp;
  return true;
}

bool LazyMotionValidator::realize_retreat(const Realized& r, const ActionRef& a, const std::string& label, Outcome& out) {
  const Arm arm = arm_of(a.arm);
  std::vector<std::string> blockers;
  bool robot = false;
  auto path = plan_free(r, a.arm, reasoning::home_config(arm), blockers, robot);
  if (!path) return false;  // nothing to learn: the transition is forbidden
  out.steps.push_back(trajectory(a.arm, *path, settings_.free_joint_speed, label, ""));
  out.next.world.arm[a.arm] = reasoning::home_config(arm);
  out.next.pending_grasp[a.arm] = -1;
  return true;
}

bool LazyMotionValidator::realize_pickup(const Realized& r, const ActionRef& a, const std::string& label, Outcome& out) {
  const int grasp = r.pending_grasp[a.arm];
  const std::optional<Pose> at = ctx_.slots.pose(a.object, a.from_slot);
  if (grasp < 0 || !at) return false;
  WorldView w = r.world;
  w.poses[a.object] = *at;
  w.present[a.object] = true;
  const reasoning::PickMotion& pm = ctx_.reasoner.pick(w, arm_of(a.arm), a.object, *at, grasp);
  if (!pm.free()) {
    if (pm.contacts.movable.empty() && other_arm_in_the_way(w, arm_of(a.arm), a.object, *at, {grasp})) return false;
    crit_or_unreach({pm.contacts.movable.begin(), pm.contacts.movable.end()}, a.arm, a.object, a.from_slot, out);
    return false;
  }
  const std::string& name = ctx_.problem.movable[a.object].name;
  out.steps.push_back(trajectory(a.arm, pm.approach, settings_.slow_joint_speed, label, ""));
  out.steps.push_back(gripper(a.arm, plan::GripperCommand::Close, std::nullopt, 0.6, label, name));
  out.steps.push_back(trajectory(a.arm, pm.lift, settings_.slow_joint_speed, label, name));
  out.next.world.arm[a.arm] = pm.lift.back();
  out.next.world.present[a.object] = false;
  out.next.held[a.arm] = a.object;
  out.next.held_grasp[a.arm] = grasp;
  out.next.pending_grasp[a.arm] = -1;
  return true;
}

bool LazyMotionValidator::realize_move_holding(const Realized& r, const ActionRef& a, const std::string& label,
                                               Outcome& out) {
  const TaskGeometry& g = ctx_.geometry;
  reasoning::Reasoner& rs = ctx_.reasoner;
  const Arm arm = arm_of(a.arm);
  const int grasp = r.held_grasp[a.arm];
  if (grasp < 0 || !ctx_.slots.rules().bottom_in_place(r.world, a.object, a.to_slot)) return false;
  // Into a zone another object still stands in: that one is in the way (and nothing else is learned).
  for (int o : ctx_.slots.rules().zone_occupants(r.world, a.object, a.to_slot))
    out.facts.push_back(g.iscrit(o, a.object, a.to_slot, a.arm));
  if (!out.facts.empty()) return false;
  // The slot as sampled, else (it does not fit the grasp held, or no motion reaches it) resampled (an
  // object's own start slot keeps its pose: sample_slot refuses it).
  std::optional<std::vector<ArmConfig>> path;
  const reasoning::PlaceMotion* place = nullptr;
  std::set<std::string> blockers;
  bool placed = true, other_arm = false;
  for (int attempt = 0; attempt <= kSlotResamples && !path; ++attempt) {
    std::optional<Pose> to = ctx_.slots.pose(a.object, a.to_slot);
    if (!to || attempt > 0) {
      if (sample_slot(ctx_, r.world, a.arm, a.object, a.to_slot, r.world.poses[a.object], grasp, &placed) < 0) break;
      to = ctx_.slots.pose(a.object, a.to_slot);
    }
    const reasoning::PlaceMotion& pl = rs.place(r.world, arm, a.object, *to, grasp);
    if (ctx_.log)
      std::fprintf(ctx_.log, "  place attempt %d grasp %d: kinematic %d hard %d movable %zu\n", attempt, grasp,
                   pl.kinematic, pl.contacts.hard, pl.contacts.movable.size());
    if (!pl.free()) {
      if (attempt == 0) blockers.insert(pl.contacts.movable.begin(), pl.contacts.movable.end());
      if (pl.contacts.hard && !reasoning::other_arm_home(r.world, arm) &&
          !rs.place(reasoning::with_other_arm_home(r.world, arm), arm, a.object, *to, grasp).contacts.hard)
        other_arm = true;
      continue;
    }
    std::vector<std::string> b;
    bool robot = false;
    path = plan_free(r, a.arm, pl.above, b, robot);
    other_arm = other_arm || (robot && !reasoning::other_arm_home(r.world, arm));
    place = &pl;
  }
  // Only the other arm where it stands now in the way: refused, not learned.
  if (!path && blockers.empty() && other_arm) return false;
  if (!path) {
    for (const std::string& b : blockers)
      if (rs.object_index(b) != a.object) out.facts.push_back(g.iscrit(rs.object_index(b), a.object, a.to_slot, a.arm));
    out.facts.push_back(placed ? g.unreach(a.arm, a.object, a.to_slot) : g.infeas(a.object, a.to_slot));
    return false;
  }
  const reasoning::PlaceMotion& pl = *place;
  const Pose to = *ctx_.slots.pose(a.object, a.to_slot);
  const std::string& name = ctx_.problem.movable[a.object].name;
  out.steps.push_back(trajectory(a.arm, *path, settings_.held_joint_speed, label, name));
  out.steps.push_back(trajectory(a.arm, pl.descend, settings_.slow_joint_speed, label, name));
  out.next.world.arm[a.arm] = pl.descend.back();
  out.next.world.poses[a.object] = to;
  return true;
}

bool LazyMotionValidator::realize_put_down(const Realized& r, const ActionRef& a, const std::string& label, Outcome& out) {
  reasoning::Reasoner& rs = ctx_.reasoner;
  const Arm arm = arm_of(a.arm);
  const int grasp = r.held_grasp[a.arm];
  const std::optional<Pose> to = ctx_.slots.pose(a.object, a.to_slot);
  if (grasp < 0 || !to) return false;
  const reasoning::PlaceMotion& pl = rs.place(r.world, arm, a.object, *to, grasp);
  if (pl.retreat.empty()) return false;
  const std::string& name = ctx_.problem.movable[a.object].name;
  Realized placed = r;
  placed.world.poses[a.object] = *to;
  placed.world.present[a.object] = true;
  placed.held[a.arm] = -1;
  placed.held_grasp[a.arm] = -1;
  placed.world.arm[a.arm] = pl.retreat.back();
  std::vector<std::string> blockers;
  bool robot = false;
  auto path = plan_free(placed, a.arm, reasoning::home_config(arm), blockers, robot);
  if (!path) return false;
  const scene::Grasp& gr = rs.grasps(a.object)[grasp];
  out.steps.push_back(gripper(a.arm, plan::GripperCommand::Open, reasoning::release_opening(gr, rs.params()), 0.5, label, name));
  out.steps.push_back(trajectory(a.arm, pl.retreat, settings_.slow_joint_speed, label, ""));
  // Home with the fingers as the motion was planned with.
  out.steps.push_back(gripper(a.arm, plan::GripperCommand::Open, geometry::yumi::kHomeGripper, 0.3, label, ""));
  out.steps.push_back(trajectory(a.arm, *path, settings_.free_joint_speed, label, ""));
  out.next = placed;
  out.next.world.arm[a.arm] = reasoning::home_config(arm);
  return true;
}

task::TransitionCheck LazyMotionValidator::check(const task::State& from, task::ActionId action, const task::State& to) {
  ++stats_.transitions;
  task::TransitionCheck out;
  const std::vector<uint64_t> key = ctx_.geometry.key(from);
  auto it = ctx_.realized.find(key);
  if (it == ctx_.realized.end()) {
    out.accepted = false;  // not on a committed path: cannot be realized (should not happen)
    ++stats_.refused;
    return out;
  }
  const Realized r = it->second;
  Outcome o = realize(r, ctx_.geometry.action(action), ctx_.geometry.task().action_name(action));
  if (ctx_.log) std::fprintf(ctx_.log, "validate %s: %s\n", ctx_.geometry.task().action_name(action).c_str(), o.ok ? "ok" : "refused");
  if (!o.ok) {
    out.accepted = false;
    for (const auto& f : o.facts)
      if (f && !from.test(*f)) out.facts_to_add.push_back(*f);
    if (ctx_.log)
      for (task::FactId f : out.facts_to_add) std::fprintf(ctx_.log, "  motion learns %s\n", ctx_.geometry.task().fact_name(f).c_str());
    ++stats_.refused;
    return out;
  }
  ctx_.realized[ctx_.geometry.key(to)] = o.next;
  steps_[{key, action}] = std::move(o.steps);
  return out;
}

std::optional<plan::HybridPlan> replay_hybrid_plan(const scene::Problem& problem, const task::Task& task,
                                                  const LazyMotionValidator& validator, const task::State& start,
                                                  const std::vector<task::ActionId>& plan,
                                                  std::vector<std::string>* names) {
  plan::HybridPlan out;
  out.problem = {problem.name, plan::problem_hash(problem)};
  out.initial.arm[0] = std::vector<double>(problem.start.left.begin(), problem.start.left.end());
  out.initial.arm[1] = std::vector<double>(problem.start.right.begin(), problem.start.right.end());
  task::State s = start;
  int index = 0;
  for (task::ActionId a : plan) {
    const std::vector<plan::PlanStep>* steps = validator.steps(s, a);
    if (!steps) return std::nullopt;
    if (!task.actions[a].auxiliary) {
      for (plan::PlanStep st : *steps) {
        st.action_index = index;
        out.steps.push_back(std::move(st));
      }
      if (names) names->push_back(task.action_name(a));
      ++index;
    }
    s = task::apply(task, s, a);
  }
  plan::PlanStep hold;
  hold.kind = plan::StepKind::Wait;
  hold.duration = 0.5;
  out.steps.push_back(hold);
  return out;
}

}  // namespace htamp::tamp
