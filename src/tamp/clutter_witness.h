// Witnessed clutter scenes: a generated cluttered table (scene/clutter.h) together with a hybrid plan that
// solves it, built constructively. Blockers are removed one at a time — each with a 3D-checked grasp (the
// reasoner's pick: IK and whole-arm collision at the grasp, along the approach and the lift), a free place
// that the same grasp reaches (spatial and manipulation reasoning, checked against the objects standing
// there now) and RRT-Connect motions in the realized world (the lazy motion planner's transitions) — until
// an arm picks the target. A scene without a witness is replaced by the seed's next variant, so the family
// stays as dense as generated: soundness comes from checking and resampling.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/robot_model.h"
#include "reasoning/reachability.h"
#include "scene/clutter.h"
#include "plan/plan.h"
#include "tamp/lazy_motion.h"

namespace htamp::tamp {

struct WitnessOptions {
  WitnessOptions() {
    motion.object_shrink = 0.001;
    motion.clearance = 0.0;
    motion.ik_attempts = 40;  // the benchmark's scenes were witnessed with these restarts: they stay the same
    rrt.held_joint_speed = rrt.free_joint_speed;  // the witnesses were proven in MuJoCo at this speed
  }
  uint64_t seed = 1;             // IK restarts, placements and RRT-Connect queries derive from it
  // The reasoner's queries. Objects keep their size (the collision world's 1 mm against touching
  // erratically), not the planner's 5 mm shrink: the witness's hand grazes nothing.
  reasoning::MotionParams motion;
  MotionSettings rrt;
  int max_removals = 24;         // objects moved before the witness gives up
  int max_depth = 4;             // blockers of blockers searched for one that can go now
  // Where a removed object is put: the table band on its arm's side (world x; |y| from y_inner across the
  // middle to y_outer on the arm's side; 5 cm or more inside the table's edges: an object that turns in
  // the friction grasp must not hang over one), clear of every object standing there by `gap`, and outside
  // discs of keep_out_radius around the target and along its approach corridor towards the robot (room for
  // the hands that open the ring and take the target).
  double place_x_min = SlotParams().x_min, place_x_max = SlotParams().x_max;  // the planner's away slots
  double place_y_inner = 0.05, place_y_outer = 0.45;
  double place_gap = 0.015;      // m
  double keep_out_radius = 0.15; // m
  double keep_out_corridor = 0.22;  // m along -x from the target
  int place_samples = 40;        // placement samples per attempt
  int place_attempts = 40;       // placements tried per object and arm
};

// One object carried away in the witness.
struct WitnessRemoval {
  std::string object;
  int arm = 0;                         // 0 left, 1 right
  std::array<bool, 2> free_pick{};     // which arms had a free 3D-checked pick of it at that moment
  std::array<bool, 2> reach{};         // which arms reach it at all (IK of some grasp, collisions ignored)
  bool one_arm() const { return !(free_pick[0] && free_pick[1]); }
};

struct ClutterWitness {
  bool ok = false;
  std::string failure;                    // why there is none
  plan::HybridPlan plan;                   // htamp-plan v1 for the MuJoCo executor
  std::vector<std::string> actions;       // the symbolic actions
  std::vector<WitnessRemoval> removals;   // in order
  int target_arm = -1;
  std::array<bool, 2> target_free_pick{}; // arms with a free pick of the target when it was taken
  // Both arms do work only they could do at that moment (a one-arm removal or the target by each arm).
  bool needs_both_arms() const;
};

ClutterWitness build_clutter_witness(const scene::ClutterScene& scene, const geometry::RobotModel& robot,
                                     const WitnessOptions& options);

// Accepts or refuses a witness beyond its construction (e.g. by running it in MuJoCo); returns "" to
// accept, else why not.
using WitnessJudge = std::function<std::string(const scene::Problem&, const plan::HybridPlan&)>;

// The witness search with places allowed closer to the target: the keep-out discs around it and along its
// corridor halved. The keep-out only saves room for the hands that come later, and every later removal and
// the target's pick are checked in 3D anyway, so a witness found this way is as sound; on the densest tables
// (N = 35-40) the default keep-out covers most of an arm's side of the table and no place is left.
WitnessOptions closer_places(WitnessOptions base);

// The witness search with tighter places as well: 8 mm (not 15) from the objects standing there and twice
// the placement samples. The gap only leaves the fingers room to open, which MuJoCo's verdict on the whole
// witness checks anyway; at N = 40 the first search witnessed 7 of the 152 scenes it tried.
WitnessOptions tight_places(WitnessOptions base);

// One witness search: its options over the seed's scenes first_variant ... first_variant + variants - 1.
struct WitnessSearch {
  WitnessOptions options;
  int first_variant = 0;
  int variants = 24;
};

struct WitnessedClutterOptions {
  // The witness searches in order, each over all its scenes before the next: a scene an earlier search
  // witnesses is never replaced by a later search's. The default places and the closer ones over the seed's
  // first 24 scenes, the default over 48 more, then closer and tight places over all 72: with the first
  // two alone, 3 of the 20 seeds at N = 35-40 had no witness (docs/clutter.md).
  std::vector<WitnessSearch> searches{{WitnessOptions{}, 0, 24},
                                      {closer_places(WitnessOptions{}), 0, 24},
                                      {WitnessOptions{}, 24, 48},
                                      {tight_places(closer_places(WitnessOptions{})), 0, 72}};
  WitnessJudge judge;  // optional; the benchmark's judges in MuJoCo (harness/witnessed_clutter.h)
};

struct WitnessedClutter {
  scene::ClutterScene scene;
  ClutterWitness witness;
  uint64_t variant = 0;                // the seed's scene that has the witness (0: the first)
  int search = 0;                      // the WitnessedClutterOptions::searches entry that found it
  std::vector<std::string> rejected;   // per earlier (search, variant): why it had no witness
};

// The seed's first scene that has a witness (and that the judge accepts), by the first search that finds
// one. Deterministic in (N, seed). Throws InputError when no search finds one in its scenes.
WitnessedClutter generate_witnessed_clutter(const scene::ClutterParams& params, const geometry::RobotModel& robot,
                                            const WitnessedClutterOptions& options);

}  // namespace htamp::tamp
