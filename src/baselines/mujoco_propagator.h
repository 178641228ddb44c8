// MuJoCo as the state propagator of Ap2 (physics-based kinodynamic planning): a state is the whole
// simulation (arms, fingers, every object), a control is a joint-velocity command for one arm held for one
// propagation step. The arm's position servos follow a setpoint that moves at the commanded velocity, with
// exactly the arithmetic of the executor on a piecewise-linear trajectory whose knots lie half a physics step
// after each propagation boundary (sim/trajectory_sampler.h, sim/executor.cpp): a plan made of the knots
// therefore replays in `htamp execute` physics step for physics step as it was planned.
// OMPL-free: states are arrays of doubles laid out by StateLayout.
#pragma once

#include <array>
#include <vector>

#include "scene/problem.h"
#include "sim/mujoco_handle.h"
#include "plan/plan.h"
#include "sim/robot_binding.h"
#include "sim/scene_builder.h"

namespace htamp::baselines {

struct PropagatorOptions {
  int arm = 1;                         // the arm the controls drive (0 left, 1 right)
  int physics_steps_per_propagation = 25;  // 0.1 s at the scene's 4 ms timestep
  double start_opening = 0.025;        // the planning arm's fingers at the start (m per finger)
  double tipped_deg = 30.0;            // an object tilted more than this makes a state invalid
  sim::SceneBuildOptions scene;
};

// Offsets into a state array. Everything MuJoCo carries from one step to the next is stored (qpos, qvel,
// the constraint solver's warm start, the actuator setpoints, time), so restoring a state and stepping is
// bit-identical to never having stopped.
struct StateLayout {
  static constexpr int kSteps = 0;     // physics steps since the plan started (an integer)
  static constexpr int kValid = 1;     // 1: no violation during the propagation that made this state
  static constexpr int kTcp = 2;       // TCP position (3), world
  static constexpr int kTcpMat = 5;    // TCP rotation (9, row-major), world
  static constexpr int kKnot = 14;     // the arm's setpoint knot (7), radians
  static constexpr int kTime = 21;     // mjData::time, s
  static constexpr int kQpos = 22;
  int nq = 0, nv = 0, nu = 0;
  int qvel() const { return kQpos + nq; }
  int warmstart() const { return qvel() + nv; }
  int ctrl() const { return warmstart() + nv; }
  int size() const { return ctrl() + nu; }
};

// Why a propagation made an invalid state (its first violation).
enum class Violation { None, JointLimit, OtherArm, Table, FellOff, Tipped };
constexpr int kViolationKinds = 6;
const char* violation_name(Violation v);

class MujocoPropagator {
 public:
  // Builds the problem's MuJoCo scene (throws htamp::InputError for a bad scene).
  MujocoPropagator(const scene::Problem& problem, const PropagatorOptions& options);

  const StateLayout& layout() const { return layout_; }
  const PropagatorOptions& options() const { return options_; }
  const mjModel* model() const { return scene_.model.get(); }
  const sim::BuiltScene& scene() const { return scene_; }
  const sim::ResolvedRobot& robot() const { return robot_; }
  const sim::RobotBinding& binding() const { return binding_; }
  double propagation_duration() const;  // s

  // The executor's state at the start of plan_initial() (the problem's start, the planning arm open).
  std::vector<double> start_state();
  // The hybrid plan's start: robot at the problem's start, the planning arm's fingers at start_opening.
  plan::PlanInitial plan_initial() const;

  // One propagation step from `from` with arm joint velocities `qdot` (7, rad/s) into `to` (may alias).
  void propagate(const double* from, const double* qdot, double* to);
  long propagations() const { return propagations_; }
  // Propagations that ended invalid, by their first violation (indexed by Violation).
  const std::array<long, kViolationKinds>& violations() const { return violations_; }

  // Loads a state into d (positions, velocities, warm start, setpoints) and computes its kinematics.
  void load(const double* state, mjData* d) const;
  // Plan time of the setpoint knot of a state with `steps` physics steps done (0 at the start, then half a
  // step after the boundary, so no physics step falls on a knot).
  double knot_time(long steps) const;

 private:
  void restore(const double* state, mjData* d) const;  // the stored fields only
  void store(const mjData* d, long steps, const double* knot, bool valid, double* state) const;
  Violation violates(const mjData* d) const;  // robot on the table or the other arm, an object fell or tipped

  scene::Problem problem_;
  PropagatorOptions options_;
  sim::RobotBinding binding_;
  sim::BuiltScene scene_;
  sim::ResolvedRobot robot_;
  StateLayout layout_;
  sim::DataPtr data_;
  sim::DataPtr kinematics_;           // a copy for the TCP of a new state
  std::vector<char> robot_geom_arm_;   // per geom: -1 not the robot, else the arm it belongs to (0, 1)
  std::vector<char> is_table_geom_;
  std::vector<double> qvel_ref_;
  long propagations_ = 0;
  std::array<long, kViolationKinds> violations_{};
};

// The planning arm's setpoint knots of consecutive states as one trajectory step of a hybrid plan.
plan::PlanStep knots_to_trajectory(const MujocoPropagator& propagator, const std::vector<const double*>& states);

}  // namespace htamp::baselines
