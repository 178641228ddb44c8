// The relaxed geometric reasoner: reachability, spatial and manipulation reasoning over one problem's
// collision scene, with the cache of geometric details. What the HTAMP heuristic (Alg. 2) and the lazy
// motion planning (Alg. 3) ask about geometry goes through here.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/ik.h"
#include "reasoning/geometry_cache.h"
#include "reasoning/manipulation.h"
#include "reasoning/reachability.h"
#include "reasoning/spatial.h"
#include "reasoning/world_view.h"

namespace htamp::reasoning {

struct ReachAnswer {
  bool ok = false;                 // a collision-free grasp exists
  int grasp = -1;                  // the free one, else the least blocked one (-1: none usable)
  bool kinematic = false;          // some grasp has an IK solution
  std::set<std::string> blockers;  // movable objects in the way of `grasp` (when !ok)
};

struct ReasonerStats {
  long pick_queries = 0, place_queries = 0, placements = 0, pick_skeletons = 0, place_skeletons = 0;
  double seconds = 0;  // all reasoning: the sum of the three below (clock, s)
  double reachability_seconds = 0, spatial_seconds = 0, manipulation_seconds = 0;  // picks / placements / places

  ReasonerStats& operator+=(const ReasonerStats& o) {
    pick_queries += o.pick_queries;
    place_queries += o.place_queries;
    placements += o.placements;
    pick_skeletons += o.pick_skeletons;
    place_skeletons += o.place_skeletons;
    seconds += o.seconds;
    reachability_seconds += o.reachability_seconds;
    spatial_seconds += o.spatial_seconds;
    manipulation_seconds += o.manipulation_seconds;
    return *this;
  }
};

// Collision-world options with movable objects shrunk by `object_shrink` (MotionParams::object_shrink).
collision::CollisionWorldOptions shrunk(double object_shrink);
// The reasoning scene's options: objects shrunk by params.object_shrink, the robot kept params.clearance
// from them.
collision::CollisionWorldOptions reasoning_world(const MotionParams& params);

class Reasoner {
 public:
  // The model must outlive the reasoner. `seed` feeds every random choice (IK restarts, placements).
  Reasoner(const scene::Problem& problem, const geometry::RobotModel& robot, const MotionParams& params, uint64_t seed);

  const scene::Problem& problem() const { return problem_; }
  const std::vector<scene::Grasp>& grasps(int object) const { return grasps_[object]; }
  int object_index(const std::string& name) const;  // -1 if absent
  const MotionParams& params() const { return params_; }

  // Single-grasp queries (cached). Pick: `object` at `at` in world w. Place: `object` in the hand put at `at`.
  const PickMotion& pick(const WorldView& w, Arm arm, int object, const Pose& at, int grasp);
  const PlaceMotion& place(const WorldView& w, Arm arm, int object, const Pose& at, int grasp);

  // How bad a set of blockers is (the least bad blocked grasp is reported); default: their number.
  using BlockerCost = std::function<double(const std::set<std::string>&)>;
  // R_rch: a free grasp of `object` at `at`, else the least blocked by `cost`. only_grasp: just that grasp.
  ReachAnswer reach(const WorldView& w, Arm arm, int object, const Pose& at, const BlockerCost& cost = nullptr,
                    std::optional<int> only_grasp = std::nullopt);
  // Removal depth of an object in world w: 0 when some grasp (either arm that reaches it) is free; k when
  // some grasp's blockers all have depth < k; kUnremovable when none (blocked by `fixed` objects, by a
  // cycle, or deeper than kMaxDepth). Cached per world.
  static constexpr int kUnremovable = 1000;
  static constexpr int kMaxDepth = 12;
  int removal_depth(const WorldView& w, int object, const std::set<int>& fixed);
  // R_rch with blockers ordered by removal: when no grasp is free, the blocked grasp whose blockers can
  // be removed first (smallest deepest removal depth, then fewest blockers).
  ReachAnswer reach_removable(const WorldView& w, Arm arm, int object, const Pose& at, const std::set<int>& fixed);
  // Which arms reach each object at all (limits removal_depth's search); default both.
  void set_arm_reach(std::vector<std::array<bool, 2>> reach) { arm_reach_ = std::move(reach); }

  // R_mnp: a grasp free at pick (`from`) and at place (`to`); held_grasp: the object is already in the
  // hand with that grasp (only the place is checked).
  TransferChoice transfer(const WorldView& w, Arm arm, int object, const Pose& from, const Pose& to,
                          std::optional<int> held_grasp = std::nullopt);
  // R_sp, with the reasoner's seed mixed into the request's.
  PlacementResult placement(int object, const Pose& current, PlacementRequest request);

  scene::CollisionScene& scene() { return scene_; }
  const geometry::IkSolver& ik(Arm arm) const { return ik_[geometry::arm_index(arm)]; }
  GeometryCache& cache() { return cache_; }
  ReasonerStats& stats() { return stats_; }

 private:
  void use_world(const WorldView& w);
  // The pick skeleton of (arm, object at `at`, grasp), computed once per solve.
  const PickSkeleton& skeleton(Arm arm, int object, const Pose& at, int grasp);
  // The answer cached under `key`, or on a miss `compute()` in the query's world (w0 with the object at
  // `at` and the arm at home), stored.
  template <class Answer, class Compute>
  const Answer& cached(std::map<QueryKey, Answer>& answers, const QueryKey& key, long& queries, double& seconds,
                       const WorldView& w0, Arm arm, int object, const Pose& at, Compute compute);

  const scene::Problem& problem_;
  MotionParams params_;
  uint64_t seed_;
  scene::CollisionScene scene_;
  geometry::IkSolver ik_[2];
  std::vector<std::vector<scene::Grasp>> grasps_;
  std::map<std::string, int> index_;  // movable object name -> index
  // object_box of an object at a pose, remembered for the last few poses it was asked at: a world's
  // objects stand still over thousands of cache look-ups, and each box costs trigonometry.
  const collision::Aabb& box_at(int object, const Pose& pose);
  struct RememberedBoxes {
    static constexpr int kSize = 4;
    std::array<Pose, kSize> poses;
    std::array<collision::Aabb, kSize> boxes;
    int count = 0, next = 0;
  };
  std::vector<RememberedBoxes> boxes_;
  GeometryCache cache_;
  ReasonerStats stats_;
  // One removal-depth search: its world, the objects that may not be removed on the way (the one asked
  // about), and which (object, k) are known removable within k removals.
  struct DepthSearch {
    WorldView world;
    std::set<int> excluded;
    std::map<std::pair<int, int>, bool> within;
    // Within one world every (arm, object) has the same candidate grasps and every grasp the same pick
    // answer: looked up once per search, not once per depth tried (answers stay in the cache's map).
    std::map<std::pair<int, int>, std::vector<int>> candidates;
    std::map<std::tuple<int, int, int>, const PickMotion*> picks;
  };
  const std::vector<int>& candidates(DepthSearch& ds, Arm arm, int object);
  const PickMotion& pick(DepthSearch& ds, Arm arm, int object, int grasp);
  DepthSearch depth_search(const WorldView& w) const;
  int depth(DepthSearch& ds, int object, const std::set<int>& fixed);
  // Can `object` be taken after at most k removals (some grasp's blockers each removable within k - 1)?
  bool removable_within(DepthSearch& ds, int object, int k, const std::set<int>& fixed);
  // The blocked grasp of `object` (arm, grasp, blockers) whose blockers' deepest removal depth is least.
  struct Blocked {
    int depth = kUnremovable;
    size_t count = 0;
    int grasp = -1;
    std::set<std::string> blockers;
  };
  Blocked best_blocked(DepthSearch& ds, Arm arm, int object, const std::set<int>& fixed);

  // Pick skeletons (the IK part of a pick, which the other movable objects do not change), keyed by the
  // arm, object, grasp and the object's pose: a pick query in a new world only checks contacts.
  std::map<QueryKey, PickSkeleton> skeletons_;
  std::map<QueryKey, PlaceSkeleton> place_skeletons_;  // the same for places
  std::vector<std::array<bool, 2>> arm_reach_;
  uint64_t applied_ = 0;
  bool any_applied_ = false;
};

}  // namespace htamp::reasoning
