// The hybrid plan: what the HTAMP planner (or a scripted client) hands to the executor. Its JSON form is
// documented in docs/plan-format.md; plan_json.h reads and writes it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace htamp::plan {

enum class PlanArm { Left, Right, Both };
enum class StepKind { Trajectory, Gripper, Wait };
enum class GripperCommand { Open, Close };

const char* plan_arm_name(PlanArm arm);  // "left" / "right" / "both"

// One executable step. Steps run one after the other; every step belongs to a symbolic action.
struct PlanStep {
  StepKind kind = StepKind::Wait;
  std::string action;          // the symbolic action, e.g. "(pick-up right a q1 p1)"; may be empty
  int action_index = -1;       // index of that action in the task plan, -1 if not given
  PlanArm arm = PlanArm::Left; // trajectory: which arm(s) move; gripper: whose gripper (not Both)
  std::string object;          // object the step manipulates (held, grasped or released), empty if none

  // Trajectory: samples of the arm joints, times in seconds from the start of the step (times[0] == 0,
  // strictly increasing). Each row has 7 values for one arm, 14 (left then right) for both, in the order
  // of HybridPlan::joints. velocities is empty (piecewise-linear interpolation) or has one row per time
  // (cubic Hermite interpolation).
  std::vector<double> times;
  std::vector<std::vector<double>> positions;
  std::vector<std::vector<double>> velocities;

  // Gripper: open to `opening` (metres per finger) or close (squeeze with the actuator's force limit).
  GripperCommand command = GripperCommand::Open;
  std::optional<double> opening;

  double duration = 0.0;       // gripper and wait steps: how long the step lasts, seconds

  double end_time() const { return kind == StepKind::Trajectory ? (times.empty() ? 0.0 : times.back()) : duration; }
};

// Which problem the plan was made for. The executor refuses a plan whose name or hash differs from the
// problem it is given.
struct PlanProblemRef {
  std::string name;
  std::string hash;  // plan::problem_hash() of the problem
};

// The robot's configuration when the plan starts; the executor puts the robot there before step 0.
struct PlanInitial {
  std::vector<double> arm[2];     // left, right (arm joint values in HybridPlan::joints order); empty = model default
  std::optional<double> gripper[2];
};

struct HybridPlan {
  int version = 1;
  PlanProblemRef problem;
  // Joint names per arm in the order the rows of a trajectory use; empty = the robot binding's arm joints.
  std::vector<std::string> joints[2];
  PlanInitial initial;
  std::vector<PlanStep> steps;

  double duration() const;  // sum of the steps' durations
};

// A gripper step: open to `opening` (m per finger; nullopt: fully) or close, taking `duration` seconds.
PlanStep gripper_step(PlanArm arm, GripperCommand cmd, std::optional<double> opening, double duration);

}  // namespace htamp::plan
