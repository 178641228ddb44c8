// The MuJoCo scene of a problem: the YuMi with its table (mjcf/yumi.xml), the fixed objects as static boxes,
// every movable object as a free body named after it, contact settings that keep friction grasps and stacks
// stable, and one inactive weld per (gripper, object) pair for the weld-grasp diagnosis mode. Composed as the
// robot file's header says (objects in place of its "htamp:objects" marker, its keyframe dropped since the
// objects add qpos) and compiled in memory through a virtual file system: nothing is written to disk.
#pragma once

#include <string>
#include <vector>

#include "scene/problem.h"
#include "sim/mujoco_handle.h"
#include "sim/robot_binding.h"

namespace htamp::sim {

struct SceneBuildOptions {
  std::string robot_mjcf_path;      // "" = the repository's mjcf/yumi.xml
  // s. Measured (results/sim/README.md): friction grasps hold as well at 0.004 as at 0.002 (20/20
  // pick-and-places each, 1.5 against 1.4 mm slip over 19 cm of carrying), the clutter and tray/shelf
  // scenes rest still (< 1 mm in 1 s) at both, and 0.004 simulates the 40-object clutter scene about twice
  // as fast, which the >= 10x real-time budget needs.
  double timestep = 0.004;
  // MuJoCo's noslip solver, run after the main one: its soft contacts otherwise let a friction grasp creep
  // under a steady load (a 0.15 kg box held 11 mm off its centre turned 6 deg in 40 s of waiting and fell on
  // the next carry). 0: off.
  int noslip_iterations = 10;
  bool grasp_welds = true;          // declare the inactive (gripper, object) welds
  int offscreen_width = 1280;       // largest frame a renderer of this model may ask for
  int offscreen_height = 960;
};

// Where the problem's things are in the compiled model.
struct SceneIndex {
  std::vector<int> movable_body;    // per Problem::movable
  std::vector<int> movable_geom;    // per Problem::movable (one geom each)
  std::vector<std::vector<int>> fixed_geoms;  // per Problem::fixed: its box parts
  std::vector<int> table_geoms;     // the table top (from the robot file)
  std::vector<int> floor_geoms;     // what catches things that fall off the table
};

struct BuiltScene {
  std::string xml;                  // the composed MJCF
  ModelPtr model;
  SceneIndex index;
};

std::string default_robot_mjcf_path();

// The robot file's text with the problem's objects, contact options and grasp welds added. Throws
// htamp::InputError (naming robot_source) when the robot text lacks the objects marker or </worldbody>.
std::string compose_scene_mjcf(const scene::Problem& problem, const std::string& robot_xml,
                               const std::string& robot_source, const SceneBuildOptions& options);

// Throws htamp::InputError when the robot file is missing or the composed scene does not compile.
BuiltScene build_scene(const scene::Problem& problem, const SceneBuildOptions& options = {});

// Index of the problem's things in a compiled scene (throws InputError for a body missing from the model).
SceneIndex index_scene(const mjModel* m, const scene::Problem& problem);


// Sets the robot's joints to the problem's start configuration (arms and fingers) and computes positions.
void apply_robot_start(const mjModel* m, mjData* d, const scene::Problem& problem, const RobotBinding& binding);

}  // namespace htamp::sim
