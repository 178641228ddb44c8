// What the geometric heuristic and the lazy motion planner share during one HTAMP trial: the problem, the
// task's geometry links, the reasoner (with its cache), the slot poses sampled so far, and the realized
// geometry of the states on the committed path (the hybrid states of Def. 4: arm configurations from
// real motions, the grasp each arm holds with).
#pragma once

#include <array>
#include <cstdio>
#include <map>
#include <optional>
#include <vector>

#include "reasoning/reasoner.h"
#include "tamp/lemma_store.h"
#include "tamp/slot_poses.h"
#include "tamp/stacking_rules.h"
#include "tamp/task_geometry.h"

namespace htamp::tamp {

using reasoning::ArmConfig;
using reasoning::Pose;
using reasoning::WorldView;

struct Realized {
  WorldView world;                          // held objects absent (their pose: where they were / go)
  std::array<int, 2> held{-1, -1};          // object per arm
  std::array<int, 2> held_grasp{-1, -1};    // grasp index per arm
  std::array<int, 2> pending_grasp{-1, -1}; // after Move: the grasp the arm is positioned for
};

struct SlotParams {
  double gap = 0.015;                 // placement clearance to every other object's slots (m)
  // Away slots where no sample is clear at `gap` and the keep-out: the same tries again at this gap (m)
  // with the keep-out halved, as the witness's closer and tight places (tamp/clutter_witness.h). 0: none.
  double tight_gap = 0.008;
  double keep_out_radius = 0.15;      // around objects the goal holds (their approach stays free) ...
  double keep_out_corridor = 0.25;    // ... and along -x towards the robot this far
  double x_min = 0.24, x_max = 0.62;  // away slots, world x (also the witness's: no witness place is out of bounds)
  // Away slots: |y| band on the arm's own side, 5 cm inside the table's edge (an object that turns in the
  // friction grasp must not hang over it).
  double y_inner = 0.0, y_outer = 0.45;
  int samples = 40;                   // placement samples per attempt
  bool most_clearance = true;         // away slots: the roomiest of the samples (PlacementRequest)
  int attempts = 8;                   // placement + manipulation tries (Alg. 1's Max)
  int near_pick_attempts = 4;         // of them, with the object in the hand: within 12 cm of the pick
  bool alternate_yaw = true;          // every other away-slot try keeps the object's yaw
  // An away slot found in the way of a later grasp or carry is resampled; later away slots keep this far
  // (m, centre to centre) from where it stood, since the hand's way there stays the same (0: not kept).
  double in_the_way_radius = 0.05;
  double fixed_keep_out = 0.06;       // m beyond a fixed object's half diagonal: no away slot there
};

// The slots' poses, how new ones are sampled, and the stacking / hand-over rules that read them.
class SlotTable {
 public:
  // `salt` varies the samples between trials (mixed into every placement request's seed).
  SlotTable(const TaskGeometry& geometry, const scene::Problem& problem, const SlotParams& params, uint64_t salt = 0);
  SlotTable(const SlotTable&) = delete;  // the rules refer to this table's poses
  SlotTable& operator=(const SlotTable&) = delete;
  // An OnTop slot's pose follows its bottom object's slot pose (nullopt while that has none).
  std::optional<Pose> pose(int object, int slot) const { return poses_.pose(object, slot); }
  void assign(int object, int slot, const Pose& pose) { poses_.assign(object, slot, pose); }
  void forget(int object, int slot) { poses_.forget(object, slot); }
  // The slot's pose was in the way of a later motion: forgotten, and later away slots keep off its spot.
  void forget_in_the_way(int object, int slot);
  const StackingRules& rules() const { return rules_; }
  // How often the slot has been sampled (each sampling round draws other samples).
  int next_round(int object, int slot) { return rounds_[{object, slot}]++; }
  // The spatial-reasoning request for a slot placed by `arm`: its region, and every other object's
  // slots as occupants (so any two slots of different objects are disjoint: no state can collide). With
  // `world`, an away slot may take the initial spot of an object that has left it there: a state in which
  // that object still stands there finds it in the way of the placement (isCrit: it must leave first).
  // `tight`: an away slot at SlotParams::tight_gap, its keep-out around held-goal objects and their
  // corridors halved (the clutter witness's closer and tight places).
  reasoning::PlacementRequest request(int object, int slot, int arm, uint64_t seed,
                                      const WorldView* world = nullptr, bool tight = false) const;
  const SlotParams& params() const { return params_; }

 private:
  const TaskGeometry& geometry_;
  const scene::Problem& problem_;
  SlotParams params_;
  SlotPoses poses_;
  StackingRules rules_;  // after poses_, which it reads
  std::vector<Eigen::Vector2d> keep_out_;
  std::vector<std::pair<Eigen::Vector2d, double>> fixed_keep_out_;  // discs around the fixed objects
  std::vector<Eigen::Vector2d> in_the_way_;  // spots of away slots found in the way (forget_in_the_way)
  std::map<std::pair<int, int>, int> rounds_;
  uint64_t salt_ = 0;
};

struct HtampContext {
  const scene::Problem& problem;
  const TaskGeometry& geometry;
  reasoning::Reasoner& reasoner;
  SlotTable& slots;
  std::map<std::vector<uint64_t>, Realized> realized;  // by TaskGeometry::key
  // The grasp the heuristic found good for carrying an object from a slot by an arm: [object][slot][arm].
  std::map<std::array<int, 3>, int> transfer_grasp;
  LemmaStore* lemmas = nullptr;  // isCrit facts kept across states and trials (none if null)
  // Where the trial narrates what it learns, validates and samples (the CLI hands in stderr under
  // --log); null: silent.
  std::FILE* log = nullptr;

  // The world of a state: its realized one if on the committed path, else from the slots (arms at home).
  WorldView world_of(const task::State& s, const DecodedState& d) const;
  const Realized* realized_of(const task::State& s) const;
};

}  // namespace htamp::tamp
