// Ap2, the paper's physics-based baseline (Muhayyuddin et al. 2018, "Randomized physics-based motion
// planning for grasping in cluttered and uncertain environments"): OMPL's control-based KPIECE over the
// whole MuJoCo state, MuJoCo as the state propagator (baselines/mujoco_propagator.h). The arm may push
// objects out of its way; a state is invalid when the robot touches the table or the other arm, or an object
// falls off the table or tips over. The goal is a grasp of the target that holds in physics: the TCP at a
// side grasp of the target where the target stands now, and closing the fingers and lifting from there lifts
// it. Only "grasp the target" problems (a single (holding ARM X) goal) are for Ap2; others are not
// applicable. Deterministic in the seed; the budget counts propagations (docs/baselines.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "baselines/mujoco_propagator.h"
#include "baselines/planner.h"
#include "geometry/robot_model.h"
#include "scene/problem.h"
#include "plan/plan.h"
#include "sim/verdict.h"

namespace htamp::baselines {

struct Ap2Options {
  uint64_t seed = 1;
  long max_propagations = 6000;     // the budget (about 60 s of one core at ~100 per second): propagation steps (0.1 s of simulation each), grasp tests included
  double timeout = 0;               // s, a safety valve only (0: none); the budget decides answers
  int arm = -1;                     // 0 left, 1 right, -1: the arm on the target's side of the robot
  double max_joint_speed = 0.8;     // rad/s, the controls' bounds
  int min_control_steps = 1, max_control_steps = 4;  // a control is held this many propagation steps
  double steer_fraction = 0.5;      // share of controls that steer towards the target's grasp (else uniform)
  double steer_noise = 0.1;         // Gaussian noise on a steering control, per joint, times its largest speed
  double goal_bias = 0.2;           // KPIECE: share of expansions from the states closest to the goal
  double cell_size = 0.005;         // m, KPIECE's grid over the TCP position (finer than the fingers' clearance:
                                    // KPIECE keeps few motions that stay within a covered cell)
  double grasp_position_tolerance = 0.01;  // m, TCP to the grasp before the fingers close
  double grasp_angle_tolerance = 0.25;     // rad
  double lift_height = 0.06;        // m, lifted after closing
  PropagatorOptions propagator;     // its arm is set from `arm`
};

struct Ap2Result {
  using Status = PlannerOutcome::Status;
  Status status = Status::NoPlan;
  std::string message;
  std::vector<std::string> plan;    // symbolic summary: the push-and-reach motion, the grasp and lift
  plan::HybridPlan hybrid;
  int arm = 1;
  long propagations = 0;            // propagation steps spent (tree growth and grasp tests)
  long grasp_tests = 0;             // states where closing and lifting was tried in physics
  long tree_motions = 0;            // KPIECE's motions
  int objects_pushed = 0;           // objects other than the target moved > 2 cm in the planned final state
  double planning_time = 0;         // s, wall clock
  double propagations_per_second = 0;
  double reach_time = 0;            // s of simulated motion to the grasp
  double best_goal_distance = 0;    // m (0.05 m per rad), least over the tree: how close the search came
  std::array<long, kViolationKinds> violations{};  // tree propagations that ended invalid, by cause
  int reachable_grasps = 0;         // the target's grasps the arm reaches at the start (steering references)
  int least_in_the_way = -1;        // over those grasps: fewest other objects in the hand's way to it (-1: none)
};

// Ap2's verdict thresholds: displaced objects are the method (it pushes), falling off and tipping are not.
sim::VerdictThresholds ap2_thresholds();

// The target of a "grasp the target" problem, or "" when Ap2 does not apply (the reason in `why`).
std::string grasp_target(const scene::Problem& problem, std::string& why);

Ap2Result solve_ap2(const scene::Problem& problem, const geometry::RobotModel& robot, const Ap2Options& options);

}  // namespace htamp::baselines
