// What the physics says after a plan ran: does every goal literal hold on the simulated state, and what
// collateral damage was done (objects that fell off the table, tipped over, or moved without being
// manipulated).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <set>
#include <string>
#include <vector>

#include "scene/problem.h"
#include "sim/robot_binding.h"
#include "sim/scene_builder.h"

namespace htamp::sim {

struct ObjectPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// World poses of the problem's movable objects (Problem::movable order) in the simulated state.
std::vector<ObjectPose> object_poses(const mjData* d, const SceneIndex& index);

struct VerdictThresholds {
  double rest_height = 0.01;        // |object bottom - surface| for "rests on" (m)
  double footprint_margin = 0.005;  // footprint may stick out of a region by this much (m)
  double upright_tilt_deg = 15.0;   // a resting object must be at most this tilted
  double tipped_tilt_deg = 30.0;    // collateral: tipped over beyond this
  double moved = 0.02;              // collateral: displaced more than this without being manipulated (m)
  double lifted = 0.02;             // holding: raised at least this much above its start (m)
};

struct LiteralOutcome {
  std::string literal;              // "(on-region a goal)"
  bool holds = false;
  std::string reason;               // why it does not hold (or "")
};

struct ObjectOutcome {
  std::string name;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();
  double displacement = 0;          // m
  double tilt_deg = 0;              // angle between the object's z axis and the world's
  bool manipulated = false;         // named by a plan step
  bool fell_off = false, tipped = false, moved_unmanipulated = false;
};

struct Verdict {
  bool goal_met = false;
  bool diverged = false;            // the simulation blew up: nothing it says can be trusted
  std::vector<LiteralOutcome> literals;
  std::vector<ObjectOutcome> objects;
  std::vector<std::string> damage;  // one line per collateral damage
  double sim_time = 0;

  bool success() const { return goal_met && damage.empty() && !diverged; }
};

Verdict judge(const scene::Problem& problem, const mjModel* m, const mjData* d, const SceneIndex& index,
              const ResolvedRobot& robot, const std::vector<ObjectPose>& start,
              const std::set<std::string>& manipulated, const VerdictThresholds& thresholds = {});

std::string verdict_to_json(const Verdict& verdict);

}  // namespace htamp::sim
