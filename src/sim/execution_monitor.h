// Execution monitoring (`htamp execute --monitor`, the sweep's `monitor` key): before each pick the
// executor reads where the object really stands, and before each place where it really sits in the hand;
// that pick's approach and lift (or that place's descent and retreat) are re-planned by IK so that the hand
// meets the object where it is (or sets it down where the plan put it). Only those two steps change: before
// the approach (descent) the hand moves the few millimetres in joint space at the pre-grasp (pre-place)
// height, and the lift (retreat) keeps the whole correction for its first 5 cm, then fades it out to the
// planned motion that follows. The plan's own poses come from its kinematics: an object's planned pose at
// a pick is where the plan last released it (or its start), its planned pose in the hand is the one the
// grasp closed on.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "geometry/ik.h"
#include "scene/problem.h"
#include "sim/executor.h"
#include "plan/plan.h"

namespace htamp::sim {

struct MonitorOptions {
  double max_shift = 0.02;          // m: an object further off its planned pose keeps the open-loop motion
  double max_turn = 0.35;           // rad about the vertical (20 deg), likewise
  double max_tilt = 0.17;           // rad (10 deg): an object standing tilted is not re-grasped
  double max_joint_change = 0.3;    // rad between a planned row and its re-planned one (beyond: IK flipped)
  double retarget_speed = 0.5;      // rad/s of the fastest joint on the moves into and out of a correction
  double min_retarget_time = 0.2;   // s, shortest such move
  // m of a lift or retreat that keep the whole correction (the fingers beside the part) before it fades
  double full_correction_distance = 0.05;
  std::FILE* log = nullptr;         // one line per measurement (null: silent)
};

// One measurement and what came of it.
struct MonitorCorrection {
  int step = -1;            // the step it was taken before: a pick's approach or a place's descent
  bool place = false;
  std::string object;
  double shift = 0;         // m, |error| corrected (horizontal and vertical)
  double turn = 0;          // rad about the vertical
  bool applied = false;
  std::string refused;      // why the open-loop motion was kept (when not applied)
};

class ExecutionMonitor : public StepMonitor {
 public:
  // The plan's rows must be in chain order (no `joints`, or the binding's order); otherwise the monitor
  // finds no pick or place to watch and says so in summary().
  ExecutionMonitor(const geometry::RobotModel& robot, const scene::Problem& problem, const plan::HybridPlan& plan,
                   MonitorOptions options = {});

  void before_step(const ObservedState& now, int step_index, std::vector<plan::PlanStep>& steps) override;

  const std::vector<MonitorCorrection>& corrections() const { return corrections_; }
  // One line: how many picks and places were measured, corrected, refused, and the largest correction.
  std::string summary() const;

 private:
  struct Event {
    int arm = 0;
    bool place = false;
    std::string object;
    bool turns = true;            // a cylinder's turn about its axis is no error
    int before = -1;              // approach (pick) or descent (place): measured before it, re-planned
    int after = -1;               // lift (pick) or retreat (place): re-planned with it
    geometry::Pose planned_object = geometry::Pose::Identity();   // pick: where it stands; place: where set down
    geometry::Pose planned_in_hand = geometry::Pose::Identity();  // place: hand_T_object as grasped in the plan
  };

  // The rows of a one-arm trajectory moved by the world correction `c` of the hand (IK from each planned
  // row): with a move from the planned first row to the corrected one in front (`lead_in`), or with the
  // correction fading to none at the last row (`fade_out`, where the next planned motion starts). Returns
  // why not (the step unchanged) when a row has no IK near the planned one, else "".
  std::string correct(plan::PlanStep& step, int arm, const geometry::Pose& c, bool lead_in, bool fade_out) const;

  MonitorOptions options_;
  geometry::IkSolver ik_[2];
  std::vector<Event> events_;
  std::vector<int> event_at_step_;  // per plan step: index into events_, or -1
  std::string unwatched_;           // why the plan has no events, if so
  std::vector<MonitorCorrection> corrections_;
};

// A monitor with the repository's robot model (geometry::default_urdf_path()), for callers that have none
// loaded; the model lives as long as the monitor that reads it.
struct MonitorWithModel {
  MonitorWithModel(const scene::Problem& problem, const plan::HybridPlan& plan, MonitorOptions options = {});
  geometry::RobotModel robot;
  ExecutionMonitor monitor;
};

}  // namespace htamp::sim
