// The lazy motion planner (Alg. 3's validator, tamp/lazy_motion.h) refuses a transition with the facts
// that explain it: on the clutter scene a Move to the target's grasp from the start is refused with
// isCrit facts naming objects of the ring around it (the grasp endpoint is blocked), and the same Move
// with the ring gone is accepted with its motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>

#include "../yumi_model.h"
#include "geometry/ik.h"
#include "scene/clutter.h"
#include "scene/collision_scene.h"
#include "tamp/htamp_planner.h"
#include "tamp/lazy_motion.h"
#include "tamp/relaxed_geometric_reasoning.h"
#include "task/successor.h"

namespace htamp::tamp {
namespace {

using htamp::testing::yumi;

struct ClutterTask {
  scene::ClutterScene cs;
  std::vector<std::array<bool, 2>> reaches;
  SymbolicTask sym;
};

// with_ring false: the target's ring removed; left_arm: where the left arm starts (else at home).
ClutterTask clutter(bool with_ring, std::optional<std::array<double, 7>> left_arm = std::nullopt) {
  scene::ClutterParams cp;
  cp.objects = 15;
  cp.seed = 1;
  ClutterTask s{scene::generate_clutter(cp), {}, {}};
  if (left_arm) s.cs.problem.start.left = *left_arm;
  if (!with_ring) {
    auto& movable = s.cs.problem.movable;
    movable.erase(std::remove_if(movable.begin(), movable.end(),
                                 [&](const scene::MovableObject& m) {
                                   return std::find(s.cs.ring.begin(), s.cs.ring.end(), m.name) != s.cs.ring.end();
                                 }),
                  movable.end());
  }
  s.reaches = arm_reach(s.cs.problem, yumi(), reasoning::MotionParams{});
  s.sym = build_symbolic_task(s.cs.problem, s.reaches, SymbolicOptions{});
  return s;
}

// The Move of `arm` to the target's grasp at its start slot.
task::ActionId move_to_target(const task::Task& t, const std::string& arm, const std::string& conf) {
  for (task::ActionId a = 0; a < t.num_actions(); ++a) {
    const std::string n = t.action_name(a);
    if (n.rfind("(move " + arm + " ", 0) == 0 && n.find(" " + conf + ")") != std::string::npos) return a;
  }
  return -1;
}

// The planner's context for a clutter task: its geometry, a reasoner (seed 1) and the slots.
struct Context {
  explicit Context(const ClutterTask& s)
      : g(s.sym), reasoner(s.cs.problem, yumi(), reasoning::MotionParams{}, 1), slots(g, s.cs.problem, SlotParams{}),
        ctx{s.cs.problem, g, reasoner, slots, {}, {}} {
    reasoner.set_arm_reach(s.reaches);
  }
  TaskGeometry g;
  reasoning::Reasoner reasoner;
  SlotTable slots;
  HtampContext ctx;
};

task::TransitionCheck check_move(const ClutterTask& s) {
  Context c(s);
  const task::State start = task::initial_state(s.sym.task);
  LazyMotionValidator validator(c.ctx, yumi(), start, MotionSettings{});
  const task::ActionId a = move_to_target(s.sym.task, "rarm", "q-red-r");
  EXPECT_GE(a, 0);
  if (a < 0) return {};
  return validator.check(start, a, task::apply(s.sym.task, start, a));
}

TEST(LazyMotion, AMoveIntoTheRingIsRefusedWithTheRingsIsCrit) {
  const ClutterTask s = clutter(true);
  const task::TransitionCheck c = check_move(s);
  EXPECT_FALSE(c.accepted);
  ASSERT_FALSE(c.facts_to_add.empty());
  for (task::FactId f : c.facts_to_add) {
    const std::string n = s.sym.task.fact_name(f);
    ASSERT_EQ(n.rfind("(iscrit ", 0), 0u) << n;
    EXPECT_NE(n.find(" q-red-r)"), std::string::npos) << n;
    bool in_ring = false;
    for (const std::string& b : s.cs.ring) in_ring = in_ring || n == "(iscrit " + b + " q-red-r)";
    EXPECT_TRUE(in_ring) << n << " names an object outside the ring";
  }
}

TEST(LazyMotion, TheSameMoveWithoutTheRingIsAccepted) {
  const ClutterTask s = clutter(false);
  const task::TransitionCheck c = check_move(s);
  EXPECT_TRUE(c.accepted);
  EXPECT_TRUE(c.facts_to_add.empty());
}

// The same Move (ring gone) with the left hand standing over the target: refused, but nothing is learned
// about the right arm: only the left arm, which moves away, is in its way (UnReach would last for good).
TEST(LazyMotion, AMoveBlockedOnlyByTheOtherArmTeachesNothing) {
  const scene::MovableObject red = clutter(false).cs.problem.movable.front();
  ASSERT_EQ(red.name, "red");
  geometry::IkRequest req;
  req.target = geometry::Pose::Identity();
  req.target.translation() = red.pose.translation();
  req.target.linear() = Eigen::Quaterniond(0, 1, 0, 0).toRotationMatrix();  // pointing down
  req.seed = 1;
  const geometry::IkResult ik = geometry::IkSolver(yumi(), geometry::Arm::Left).solve(req);
  ASSERT_TRUE(ik.ok());
  std::array<double, 7> left{};
  for (int k = 0; k < 7; ++k) left[k] = ik.solutions.front()[k];
  const ClutterTask s = clutter(false, left);
  const task::TransitionCheck c = check_move(s);
  EXPECT_FALSE(c.accepted);
  for (task::FactId f : c.facts_to_add) ADD_FAILURE() << "learned " << s.sym.task.fact_name(f);
}

// Putting an object back where it started never moves its start slot: every state that has the object
// there means the problem's pose (clutter-15 scene 9 seed 1: a carry back to the start slot resampled it
// 29 cm away, and the plan's later pick of the object closed on air there).
TEST(LazyMotion, AnObjectsStartSlotIsNeverResampled) {
  const ClutterTask s = clutter(true);
  Context c(s);
  const TaskGeometry& g = c.g;
  const reasoning::WorldView world = reasoning::initial_world(s.cs.problem);
  int checked = 0;
  for (int o = 0; o < g.num_objects(); ++o)
    for (int arm = 0; arm < 2; ++arm) {
      if (!s.reaches[o][arm]) continue;
      const scene::MovableObject& m = s.cs.problem.movable[o];
      ASSERT_EQ(g.symbolic().objects[o].slots[0].kind, Slot::Kind::Initial);
      EXPECT_EQ(sample_slot(c.ctx, world, arm, o, 0, m.pose, std::nullopt), -1) << m.name;
      const std::optional<geometry::Pose> at = c.slots.pose(o, 0);
      ASSERT_TRUE(at) << m.name;
      EXPECT_LT((at->translation() - m.pose.translation()).norm(), 1e-9) << m.name << " start slot moved";
      ++checked;
    }
  EXPECT_GT(checked, 10);
}

// The plan's knots replayed in a collision world of the problem (a part attached where the gripper
// closes on it, left where it opens): the least distance (m) from a carrying arm and its part to anything
// else at the knots of every carry's free motion farther than 0.1 rad (max-norm) from its ends (near an
// end the lift or the descent goes on in the open). `carries`: how many free carry motions were measured.
double closest_carry_knot(const scene::Problem& p, const plan::HybridPlan& plan, int& carries) {
  scene::CollisionScene cs = scene::make_collision_scene(yumi(), p);
  const auto config = [](const std::vector<double>& row) {
    geometry::ArmConfig q;
    for (int k = 0; k < geometry::kArmDof; ++k) q[k] = row.at(k);
    return q;
  };
  for (int a = 0; a < 2; ++a)
    if (!plan.initial.arm[a].empty()) cs.world.set_arm(geometry::arm_of(a), config(plan.initial.arm[a]));
  double closest = 1.0;
  carries = 0;
  int measured_action = -1;
  for (const plan::PlanStep& st : plan.steps) {
    if (st.arm == plan::PlanArm::Both) continue;
    const geometry::Arm arm = st.arm == plan::PlanArm::Left ? geometry::Arm::Left : geometry::Arm::Right;
    if (st.kind == plan::StepKind::Gripper && !st.object.empty()) {
      const collision::ObjectId id = cs.id(st.object);
      if (st.command == plan::GripperCommand::Close) cs.world.attach(id, arm);
      else if (cs.world.holder(id)) cs.world.detach(id);
      continue;
    }
    if (st.kind != plan::StepKind::Trajectory) continue;
    // A carry's free motion: the first trajectory of a moveholding action.
    const bool carry = st.action.rfind("(moveholding", 0) == 0 && st.action_index != measured_action;
    if (carry) {
      measured_action = st.action_index;
      ++carries;
    }
    const geometry::ArmConfig first = config(st.positions.front()), last = config(st.positions.back());
    for (const std::vector<double>& row : st.positions) {
      const geometry::ArmConfig q = config(row);
      cs.world.set_arm(arm, q);
      if (carry && (q - first).cwiseAbs().maxCoeff() > 0.1 && (q - last).cwiseAbs().maxCoeff() > 0.1)
        closest = std::min(closest, cs.world.min_distance(collision::RobotQuery::only_arm(arm), 0.1));
    }
  }
  return closest;
}

// Clutter-15 scene 1 planned: its blockers' carries keep MotionSettings::held_clearance (8 mm, less a
// tenth for the discrete checks) from everything else (10.2 mm at the closest knot); planned with the
// free motions' own 3 mm, one comes closer (5.6 mm).
TEST(LazyMotion, ACarryKeepsItsPartClearOfStandingObjects) {
  const ClutterTask s = clutter(true);
  for (const double held : {0.008, 0.0}) {
    HtampOptions o;
    o.rrt.held_clearance = held;
    const HtampResult r = solve_htamp(s.cs.problem, yumi(), o);
    ASSERT_EQ(r.status, HtampResult::Status::Solved) << r.message;
    int carries = 0;
    const double closest = closest_carry_knot(s.cs.problem, r.hybrid, carries);
    EXPECT_GE(carries, 2);
    if (held > 0) EXPECT_GE(closest, 0.9 * held) << carries << " carries";
    else EXPECT_LT(closest, 0.0072) << carries << " carries";
  }
}

}  // namespace
}  // namespace htamp::tamp
