#include "sim/execution_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/model_paths.h"
#include "sim/robot_binding.h"

namespace htamp::sim {

using geometry::Pose;

namespace {

int arm_of(plan::PlanArm a) { return a == plan::PlanArm::Right ? 1 : 0; }

geometry::ArmConfig row_config(const std::vector<double>& row, int offset) {
  geometry::ArmConfig q;
  for (int j = 0; j < geometry::kArmDof; ++j) q[j] = row[offset + j];
  return q;
}

std::vector<double> config_row(const geometry::ArmConfig& q) { return std::vector<double>(q.data(), q.data() + q.size()); }

// The correction that takes pose `from` to pose `to` in the plane: a turn about the vertical through `from`
// (none when `turns` is false) and a translation; tilts are left alone (they are not the hand's to fix).
Pose planar_correction(const Pose& from, const Pose& to, bool turns, double& yaw) {
  const Eigen::Matrix3d r = to.linear() * from.linear().transpose();
  yaw = turns ? std::atan2(r(1, 0), r(0, 0)) : 0.0;
  return Eigen::Translation3d(to.translation()) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::Translation3d(-from.translation());
}

double tilt(const Pose& p) { return std::acos(std::clamp(p.linear()(2, 2), -1.0, 1.0)); }

// Nearest step from `from` (exclusive) in `direction` (-1: back, +1: on) that is a one-arm trajectory of
// `arm`, or -1; stops at a two-arm trajectory and at that arm's other grasp events (a close, or an opening
// that releases an object).
int nearest_trajectory(const std::vector<plan::PlanStep>& steps, int from, int arm, int direction) {
  for (int i = from + direction; i >= 0 && i < static_cast<int>(steps.size()); i += direction) {
    const plan::PlanStep& s = steps[i];
    if (s.kind == plan::StepKind::Trajectory && s.arm == plan::PlanArm::Both) return -1;
    if (s.kind == plan::StepKind::Trajectory && arm_of(s.arm) == arm) return i;
    if (s.kind == plan::StepKind::Gripper && arm_of(s.arm) == arm && !s.object.empty()) return -1;
  }
  return -1;
}

}  // namespace

ExecutionMonitor::ExecutionMonitor(const geometry::RobotModel& robot, const scene::Problem& problem,
                                   const plan::HybridPlan& plan, MonitorOptions options)
    : options_(options), ik_{geometry::IkSolver(robot, geometry::Arm::Left), geometry::IkSolver(robot, geometry::Arm::Right)} {
  event_at_step_.assign(plan.steps.size(), -1);
  const RobotBinding binding = yumi_binding();
  for (int a = 0; a < 2; ++a)
    if (!plan.joints[a].empty() && plan.joints[a] != binding.arm[a].joints) {
      unwatched_ = "the plan's joints are not in chain order";
      return;
    }
  // The plan's kinematics: where each arm is after each step, where each object stands, what each hand holds.
  geometry::ArmConfig q[2];
  const std::array<double, 7>* start[2] = {&problem.start.left, &problem.start.right};
  for (int a = 0; a < 2; ++a)
    for (int j = 0; j < geometry::kArmDof; ++j)
      q[a][j] = plan.initial.arm[a].empty() ? (*start[a])[j] : plan.initial.arm[a][j];
  std::vector<Pose> at;
  for (const scene::MovableObject& m : problem.movable) at.push_back(m.pose);
  auto object_index = [&](const std::string& name) {
    for (std::size_t i = 0; i < problem.movable.size(); ++i)
      if (problem.movable[i].name == name) return static_cast<int>(i);
    return -1;
  };
  struct Held {
    int object = -1;
    Pose in_hand = Pose::Identity();
  } held[2];
  const int n = static_cast<int>(plan.steps.size());
  for (int i = 0; i < n; ++i) {
    const plan::PlanStep& s = plan.steps[i];
    if (s.kind == plan::StepKind::Trajectory && !s.positions.empty()) {
      const std::vector<double>& last = s.positions.back();
      if (s.arm == plan::PlanArm::Both) {
        if (last.size() == 2 * geometry::kArmDof) q[0] = row_config(last, 0), q[1] = row_config(last, geometry::kArmDof);
      } else if (last.size() == geometry::kArmDof) {
        q[arm_of(s.arm)] = row_config(last, 0);
      }
      continue;
    }
    if (s.kind != plan::StepKind::Gripper || s.object.empty()) continue;
    const int a = arm_of(s.arm);
    const int o = object_index(s.object);
    if (o < 0) continue;
    const Pose hand = ik_[a].kinematics().tcp(q[a]);
    Event e;
    e.arm = a;
    e.object = s.object;
    e.turns = problem.movable[o].shape != scene::ShapeKind::Cylinder;
    if (s.command == plan::GripperCommand::Close) {
      held[a] = {o, hand.inverse() * at[o]};
      e.planned_object = at[o];
      e.before = nearest_trajectory(plan.steps, i, a, -1);
      e.after = nearest_trajectory(plan.steps, i, a, +1);
      if (e.before >= 0 && !plan.steps[e.before].object.empty()) e.before = -1;  // no approach of its own
    } else {
      if (held[a].object != o) continue;
      at[o] = hand * held[a].in_hand;
      e.place = true;
      e.planned_object = at[o];
      e.planned_in_hand = held[a].in_hand;
      held[a].object = -1;
      e.before = nearest_trajectory(plan.steps, i, a, -1);
      e.after = nearest_trajectory(plan.steps, i, a, +1);
      if (e.before >= 0 && plan.steps[e.before].object != s.object) e.before = -1;  // not its descent
    }
    if (e.before < 0 || event_at_step_[e.before] >= 0) continue;
    if (e.after >= 0 && event_at_step_[e.after] >= 0) e.after = -1;
    event_at_step_[e.before] = static_cast<int>(events_.size());
    events_.push_back(e);
  }
  if (events_.empty() && unwatched_.empty()) unwatched_ = "the plan has no pick or place to watch";
}

std::string ExecutionMonitor::correct(plan::PlanStep& step, int arm, const Pose& c, bool lead_in, bool fade_out) const {
  if (step.kind != plan::StepKind::Trajectory || step.arm == plan::PlanArm::Both || step.positions.empty()) return "not a one-arm motion";
  const geometry::IkSolver& ik = ik_[arm];
  const double yaw = std::atan2(c.linear()(1, 0), c.linear()(0, 0));
  std::vector<std::vector<double>> rows;
  geometry::ArmConfig previous;
  const std::size_t n = step.positions.size();
  for (const std::vector<double>& row : step.positions)
    if (row.size() != geometry::kArmDof) return "not a one-arm motion";
  std::vector<Pose> planned_tcp;  // per row, the hand where the plan has it
  planned_tcp.reserve(n);
  for (const std::vector<double>& row : step.positions) planned_tcp.push_back(ik.kinematics().tcp(row_config(row, 0)));
  // Fading out, the correction stays whole while the hand is within full_correction_distance of where
  // the motion starts (the fingers still beside the part), then shrinks to nothing at its last row, where
  // the next planned motion begins.
  std::size_t whole = n;  // rows before this one keep the whole correction
  if (fade_out) {
    whole = 0;
    while (whole + 1 < n && (planned_tcp[whole].translation() - planned_tcp.front().translation()).norm() <
                                options_.full_correction_distance)
      ++whole;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const geometry::ArmConfig planned = row_config(step.positions[k], 0);
    const double w =
        k < whole ? 1.0 : 1.0 - static_cast<double>(k - whole + 1) / static_cast<double>(n - whole);
    const Pose ck = Eigen::Translation3d(w * c.translation()) * Eigen::AngleAxisd(w * yaw, Eigen::Vector3d::UnitZ());
    geometry::IkRequest r;
    r.target = ck * planned_tcp[k];
    r.preferred = k == 0 ? planned : previous;
    // Millimetres from a planned row: the neighbouring row is the seed, and restarts must stay near it.
    r.max_attempts = 8;
    r.accept = [&](const geometry::ArmConfig& q) {
      return (q - planned).cwiseAbs().maxCoeff() <= options_.max_joint_change;
    };
    const geometry::IkResult got = ik.solve(r);
    if (!got.ok()) return "no IK at row " + std::to_string(k) + " of " + std::to_string(n);
    previous = got.solutions.front();
    rows.push_back(config_row(previous));
  }
  std::vector<double> times = step.times;
  if (lead_in) {
    double d = 0;
    for (std::size_t j = 0; j < rows.front().size(); ++j) d = std::max(d, std::abs(rows.front()[j] - step.positions.front()[j]));
    const double t = std::max(options_.min_retarget_time, d / options_.retarget_speed);
    for (double& x : times) x += t;
    times.insert(times.begin(), 0.0);
    rows.insert(rows.begin(), step.positions.front());
  }
  step.times = std::move(times);
  step.positions = std::move(rows);
  step.velocities.clear();  // planned velocities belong to the planned rows
  return "";
}

void ExecutionMonitor::before_step(const ObservedState& now, int index, std::vector<plan::PlanStep>& steps) {
  if (index < 0 || index >= static_cast<int>(event_at_step_.size()) || event_at_step_[index] < 0) return;
  const Event& e = events_[event_at_step_[index]];
  MonitorCorrection m;
  m.step = index;
  m.place = e.place;
  m.object = e.object;
  const std::optional<Pose> object = now.object_pose ? now.object_pose(e.object) : std::nullopt;
  double yaw = 0;
  Pose c = Pose::Identity();
  if (!object) {
    m.refused = "not in the simulation";
  } else if (!e.place) {
    // The hand goes where the object stands: the planned grasp moved with the object's error.
    if (tilt(*object) > options_.max_tilt) m.refused = "stands tilted";
    c = planar_correction(e.planned_object, *object, e.turns, yaw);
    m.shift = (object->translation() - e.planned_object.translation()).norm();
  } else {
    // Where the object would be set down with the hand at the planned release, from its pose in the hand now.
    const Pose hand = ik_[e.arm].kinematics().tcp(now.arm[e.arm]);
    const Pose release = ik_[e.arm].kinematics().tcp(row_config(steps[e.before].positions.back(), 0));
    const Pose would = release * (hand.inverse() * *object);
    c = planar_correction(would, e.planned_object, e.turns, yaw);
    m.shift = (would.translation() - e.planned_object.translation()).norm();
  }
  m.turn = yaw;
  if (m.refused.empty() && m.shift > options_.max_shift) m.refused = "too far off";
  if (m.refused.empty() && std::abs(yaw) > options_.max_turn) m.refused = "turned too far";
  if (m.refused.empty()) {
    plan::PlanStep before = steps[e.before];
    m.refused = correct(before, e.arm, c, true, false);
    plan::PlanStep after = e.after >= 0 ? steps[e.after] : plan::PlanStep{};
    if (m.refused.empty() && e.after >= 0) m.refused = correct(after, e.arm, c, false, true);
    if (m.refused.empty()) {
      steps[e.before] = std::move(before);
      if (e.after >= 0) steps[e.after] = std::move(after);
      m.applied = true;
    }
  }
  if (options_.log)
    std::fprintf(options_.log, "monitor: step %d, %s %s: error %.2f mm, %.2f deg: %s\n", index, e.place ? "place" : "pick",
                 e.object.c_str(), 1000 * m.shift, m.turn * 180 / M_PI, m.applied ? "re-planned" : m.refused.c_str());
  corrections_.push_back(m);
}

MonitorWithModel::MonitorWithModel(const scene::Problem& problem, const plan::HybridPlan& plan, MonitorOptions options)
    : robot(geometry::RobotModel::from_urdf_file(geometry::default_urdf_path())),
      monitor(robot, problem, plan, options) {}

std::string ExecutionMonitor::summary() const {
  if (!unwatched_.empty()) return "monitor: nothing corrected (" + unwatched_ + ")";
  int picks = 0, places = 0, applied = 0;
  double shift = 0, turn = 0;
  std::string refused;
  for (const MonitorCorrection& m : corrections_) {
    (m.place ? places : picks) += 1;
    if (m.applied) {
      ++applied;
      shift = std::max(shift, m.shift);
      turn = std::max(turn, std::abs(m.turn));
    } else {
      refused += std::string(refused.empty() ? "" : ", ") + (m.place ? "place " : "pick ") + m.object + " at step " +
                 std::to_string(m.step) + ": " + m.refused;
    }
  }
  char line[160];
  std::snprintf(line, sizeof line, "monitor: %d picks and %d places measured, %d re-planned (largest %.1f mm, %.1f deg)",
                picks, places, applied, 1000 * shift, turn * 180 / M_PI);
  return std::string(line) + (refused.empty() ? "" : "; kept open-loop: " + refused);
}

}  // namespace htamp::sim
