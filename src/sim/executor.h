// Runs a hybrid plan in MuJoCo: position actuators track each trajectory (the setpoint is interpolated at
// every physics step), grippers close on objects and lift them by friction (or, for diagnosis, by a weld
// switched on at the moment of grasping), and the arm that has nothing to do holds its position.
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "geometry/types.h"
#include "plan/plan.h"
#include "sim/robot_binding.h"

namespace htamp::sim {

// Told about the simulation as it runs, e.g. to record frames. Every call happens between physics steps,
// with mjData consistent (positions and kinematics of the same instant).
class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  virtual void on_start(const mjModel*, mjData*) {}
  // After every physics step; step_index is the plan step being executed (steps.size() while settling).
  virtual void on_physics_step(const mjModel*, mjData*, int /*step_index*/) {}
  // When a plan step has finished (and once more, with step_index == steps.size(), after settling).
  virtual void on_step_end(const mjModel*, mjData*, int /*step_index*/, const std::string& /*label*/) {}
};

// What an execution monitor reads from the simulation between steps: the arms' joint positions (chain order,
// as geometry::ArmConfig) and where a movable object is (nullopt: no such object).
struct ObservedState {
  double time = 0;
  geometry::ArmConfig arm[2] = {geometry::ArmConfig::Zero(), geometry::ArmConfig::Zero()};
  std::function<std::optional<geometry::Pose>(const std::string& object)> object_pose;
};

// Execution monitoring: called before each plan step with the steps still to run, it may revise that step
// and the later ones from the observed state (it changes their samples, never their number, so step indices
// and records keep their meaning).
class StepMonitor {
 public:
  virtual ~StepMonitor() = default;
  virtual void before_step(const ObservedState& now, int step_index, std::vector<plan::PlanStep>& steps) = 0;
};

struct ExecutionOptions {
  bool weld_grasps = false;           // attach grasped objects with welds instead of friction
  double settle_time = 1.0;           // seconds simulated after the last step, before the verdict
  bool gravity_compensation = true;   // feed the arms' bias forces (gravity, Coriolis) forward
  // Before a release (a gripper opening that names its object) the hand lowers the object straight down
  // until it touches something other than the robot, at most this far (m; 0: release where the plan says),
  // at release_speed (m/s): a part held a little higher in the fingers than planned is set down, not dropped.
  double release_search = 0.01;
  double release_speed = 0.02;
  ExecutionObserver* observer = nullptr;
  StepMonitor* monitor = nullptr;     // null: open loop, the plan as written
};

struct StepRecord {
  double start_time = 0;
  double end_time = 0;
};

struct ExecutionResult {
  std::vector<StepRecord> steps;
  double sim_time = 0;                  // including the settle period
  long physics_steps = 0;
  std::set<std::string> manipulated;    // objects named by the plan's steps
  bool diverged = false;                // MuJoCo reported unstable accelerations or NaN
};

// Resolves the plan's joint and object names against the model. Throws htamp::InputError naming the field
// (e.g. "steps[3].object: unknown object 'x'") when the plan does not fit the model.
void check_plan_against_model(const plan::HybridPlan& plan, const mjModel* m, const RobotBinding& binding,
                              const std::string& source_name);

// The weld equality that attaches `object` to `arm`'s hand in weld-grasp mode (declared inactive by the
// scene builder), e.g. "grasp_left_a".
std::string grasp_weld_name(int arm, const std::string& object);

class Executor {
 public:
  // m and d stay owned by the caller; d holds the initial state of the scene (objects at rest). The model is
  // not const because MuJoCo 2.2 keeps the welds' active flags and relative poses in mjModel.
  Executor(mjModel* m, mjData* d, const RobotBinding& binding);

  // Puts the robot at the plan's initial configuration, runs every step and the settle period.
  ExecutionResult run(const plan::HybridPlan& plan, const ExecutionOptions& options);

  const ResolvedRobot& robot() const { return robot_; }

 private:
  struct ArmMap {                     // plan row column -> binding joint index
    std::vector<int> column_to_joint;
  };

  void apply_initial(const plan::HybridPlan& plan);
  ObservedState observe() const;
  void physics_step(const ExecutionOptions& options, const std::vector<double>& qvel_ref);
  void set_gripper_ctrl(int arm, double opening);
  double gripper_ctrl(int arm) const;
  void switch_weld(int arm, const std::string& object, bool on);
  // The object touches a body that is not the robot's.
  bool rests_on_something(int body) const;
  // Moves the arm's TCP straight down (orientation kept) until `body` rests on something or `depth` is done;
  // returns the distance lowered (m).
  double lower_until_contact(int arm, int body, const ExecutionOptions& options, std::vector<double>& qvel_ref,
                             const std::function<void()>& after_step);

  mjModel* m_;
  mjData* d_;
  RobotBinding binding_;
  ResolvedRobot robot_;
  ArmMap map_[2];
  std::vector<double> ctrl_hold_;     // current actuator setpoints
};

}  // namespace htamp::sim
