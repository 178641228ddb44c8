#include "reasoning/reasoner.h"

#include <algorithm>

#include "core/stopwatch.h"
#include "reasoning/shelf_entry.h"

namespace htamp::reasoning {

collision::CollisionWorldOptions shrunk(double object_shrink) {
  collision::CollisionWorldOptions o;
  o.object_shrink = object_shrink;
  return o;
}

collision::CollisionWorldOptions reasoning_world(const MotionParams& params) {
  collision::CollisionWorldOptions o = shrunk(params.object_shrink);
  o.robot_clearance = params.clearance;
  return o;
}

Reasoner::Reasoner(const scene::Problem& problem, const geometry::RobotModel& robot, const MotionParams& params,
                   uint64_t seed)
    : problem_(problem),
      params_(params),
      seed_(seed),
      scene_(scene::make_collision_scene(robot, problem, reasoning_world(params))),
      ik_{geometry::IkSolver(robot, Arm::Left), geometry::IkSolver(robot, Arm::Right)} {
  for (const scene::MovableObject& m : problem.movable) {
    grasps_.push_back(scene::object_grasps(problem, m));
    index_.emplace(m.name, static_cast<int>(index_.size()));
  }
  boxes_.resize(problem.movable.size());
}

const collision::Aabb& Reasoner::box_at(int object, const Pose& pose) {
  RememberedBoxes& r = boxes_[object];
  for (int k = 0; k < r.count; ++k)
    if (r.poses[k].matrix() == pose.matrix()) return r.boxes[k];
  const int k = r.next;
  r.next = (r.next + 1) % RememberedBoxes::kSize;
  r.count = std::min(r.count + 1, RememberedBoxes::kSize);
  r.poses[k] = pose;
  r.boxes[k] = object_box(problem_.movable[object], pose);
  return r.boxes[k];
}

int Reasoner::object_index(const std::string& name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? -1 : it->second;
}

void Reasoner::use_world(const WorldView& w) {
  const uint64_t k = w.key();
  if (any_applied_ && k == applied_) return;
  apply_world(w, problem_, scene_);
  applied_ = k;
  any_applied_ = true;
}

template <class Answer, class Compute>
const Answer& Reasoner::cached(std::map<QueryKey, Answer>& answers, const QueryKey& key, long& queries,
                               double& seconds, const WorldView& w0, Arm arm, int object, const Pose& at,
                               Compute compute) {
  auto it = answers.find(key);
  if (it != answers.end()) {
    ++cache_.hits;
    return it->second;
  }
  ++cache_.misses;
  ScopedTimer sw(stats_.seconds), part(seconds);
  ++queries;
  WorldView w = w0;
  w.poses[object] = at;
  w.present[object] = true;
  w.arm[geometry::arm_index(arm)] = home_config(arm);
  use_world(w);
  return answers.emplace(key, compute()).first->second;
}

const PickSkeleton& Reasoner::skeleton(Arm arm, int object, const Pose& at, int grasp) {
  // The IK part depends on the object's pose and the grasp alone: computed with the other arm at home (a
  // posture that meets the other arm elsewhere shows as a hard contact in pick_contacts).
  const QueryKey sk{0, geometry::arm_index(arm), object, grasp,
                    WorldView{}.query_key(object, at, arm, [](int, const Pose&) { return false; }, false)};
  auto it = skeletons_.find(sk);
  if (it != skeletons_.end()) return it->second;
  ScopedTimer sw(stats_.seconds), part(stats_.reachability_seconds);
  ++stats_.pick_skeletons;
  const geometry::RobotState saved = scene_.world.robot_state();
  const Arm other = geometry::other_arm(arm);
  scene_.world.set_arm(other, home_config(other));
  PickSkeleton s = pick_skeleton(ik(arm), scene_, problem_.movable[object], at, grasps_[object][grasp], params_,
                                 seed_ ^ sk.seed());
  scene_.world.set_robot_state(saved);
  return skeletons_.emplace(sk, std::move(s)).first->second;
}

const PickMotion& Reasoner::pick(const WorldView& w0, Arm arm, int object, const Pose& at, int grasp) {
  const PickSkeleton& sk = skeleton(arm, object, at, grasp);
  // The answer depends on the objects the skeleton's sweep meets and the other arm, nothing else.
  const uint64_t world = w0.query_key(object, at, arm, [&](int o, const Pose& p) {
    return sk.sweep.meets(box_at(o, p));
  });
  const QueryKey key{0, geometry::arm_index(arm), object, grasp, world};
  return cached(cache_.picks, key, stats_.pick_queries, stats_.reachability_seconds, w0, arm, object, at, [&] {
    return pick_contacts(sk, arm, scene_, problem_.movable[object], at, grasps_[object][grasp], params_);
  });
}

const PlaceMotion& Reasoner::place(const WorldView& w0, Arm arm, int object, const Pose& at, int grasp) {
  const QueryKey sk{1, geometry::arm_index(arm), object, grasp,
                    WorldView{}.query_key(object, at, arm, [](int, const Pose&) { return false; }, false)};
  auto it = place_skeletons_.find(sk);
  if (it == place_skeletons_.end()) {
    ScopedTimer sw(stats_.seconds), part(stats_.manipulation_seconds);
    ++stats_.place_skeletons;
    it = place_skeletons_.emplace(sk, place_skeleton(ik(arm), scene_, problem_.movable[object], at, grasps_[object][grasp],
                                                     params_, home_config(arm), seed_ ^ sk.seed(),
                                                     under_ceiling(problem_, problem_.movable[object], at))).first;
  }
  const PlaceSkeleton& skeleton = it->second;
  const uint64_t world = w0.query_key(object, at, arm, [&](int o, const Pose& p) {
    return skeleton.sweep.meets(box_at(o, p));
  });
  const QueryKey key{1, geometry::arm_index(arm), object, grasp, world};
  return cached(cache_.places, key, stats_.place_queries, stats_.manipulation_seconds, w0, arm, object, at, [&] {
    return place_contacts(skeleton, arm, scene_, problem_.movable[object], at, grasps_[object][grasp], params_);
  });
}

ReachAnswer Reasoner::reach(const WorldView& w, Arm arm, int object, const Pose& at,
                            const BlockerCost& cost, std::optional<int> only_grasp) {
  ReachAnswer out;
  std::vector<int> candidates =
      only_grasp ? std::vector<int>{*only_grasp} : candidate_grasps(arm, at, grasps_[object], params_.max_grasps);
  bool have = false;
  double best = 0;
  for (int g : candidates) {
    const PickMotion& m = pick(w, arm, object, at, g);
    if (!m.kinematic) continue;
    out.kinematic = true;
    if (m.free()) {
      out.ok = true;
      out.grasp = g;
      out.blockers.clear();
      return out;
    }
    if (m.contacts.hard) continue;
    const double c = cost ? cost(m.contacts.movable) : static_cast<double>(m.contacts.movable.size());
    if (!have || c < best) {
      have = true;
      best = c;
      out.grasp = g;
      out.blockers = m.contacts.movable;
    }
  }
  return out;
}

Reasoner::DepthSearch Reasoner::depth_search(const WorldView& w) const {
  DepthSearch ds;
  ds.world = w;
  return ds;
}

const std::vector<int>& Reasoner::candidates(DepthSearch& ds, Arm arm, int object) {
  const auto key = std::make_pair(geometry::arm_index(arm), object);
  auto it = ds.candidates.find(key);
  if (it == ds.candidates.end())
    it = ds.candidates.emplace(key, candidate_grasps(arm, ds.world.poses[object], grasps_[object], params_.max_grasps)).first;
  return it->second;
}

const PickMotion& Reasoner::pick(DepthSearch& ds, Arm arm, int object, int grasp) {
  const auto key = std::make_tuple(geometry::arm_index(arm), object, grasp);
  auto it = ds.picks.find(key);
  if (it == ds.picks.end()) it = ds.picks.emplace(key, &pick(ds.world, arm, object, ds.world.poses[object], grasp)).first;
  return *it->second;
}

Reasoner::Blocked Reasoner::best_blocked(DepthSearch& ds, Arm arm, int object, const std::set<int>& fixed) {
  Blocked best;
  for (int g : candidates(ds, arm, object)) {
    const PickMotion& m = pick(ds, arm, object, g);
    if (!m.kinematic || m.contacts.hard) continue;
    int d = 0;
    for (const std::string& name : m.contacts.movable) {
      const int b = object_index(name);
      const int db = (b < 0 || fixed.count(b)) ? kUnremovable : depth(ds, b, fixed);
      d = std::max(d, db);
      if (d >= kUnremovable) break;
    }
    const size_t n = m.contacts.movable.size();
    if (best.grasp < 0 || d < best.depth || (d == best.depth && n < best.count)) {
      best.depth = d;
      best.count = n;
      best.grasp = g;
      best.blockers = m.contacts.movable;
    }
    if (n == 0) break;
  }
  return best;
}

// The least fixpoint of depth(o) = min over grasps of 1 + max over its blockers, by iterative deepening:
// exact on blocking cycles (a depth-first search with a visited set is not: what it cut stays cut).
bool Reasoner::removable_within(DepthSearch& ds, int object, int k, const std::set<int>& fixed) {
  const auto key = std::make_pair(object, k);
  if (auto it = ds.within.find(key); it != ds.within.end()) return it->second;
  if (k > 0 && removable_within(ds, object, k - 1, fixed)) return ds.within[key] = true;
  bool found = false;
  for (Arm arm : {Arm::Left, Arm::Right}) {
    if (found) break;
    if (!arm_reach_.empty() && !arm_reach_[object][geometry::arm_index(arm)]) continue;
    for (int g : candidates(ds, arm, object)) {
      const PickMotion& m = pick(ds, arm, object, g);
      if (!m.kinematic || m.contacts.hard) continue;
      if (k == 0 && !m.contacts.movable.empty()) continue;
      bool all = true;
      for (const std::string& name : m.contacts.movable) {
        const int b = object_index(name);
        if (b < 0 || fixed.count(b) || ds.excluded.count(b) || !removable_within(ds, b, k - 1, fixed)) {
          all = false;
          break;
        }
      }
      if (all) {
        found = true;
        break;
      }
    }
  }
  return ds.within[key] = found;
}

int Reasoner::depth(DepthSearch& ds, int object, const std::set<int>& fixed) {
  if (ds.excluded.count(object)) return kUnremovable;
  for (int k = 0; k <= kMaxDepth; ++k)
    if (removable_within(ds, object, k, fixed)) return k;
  return kUnremovable;
}

int Reasoner::removal_depth(const WorldView& w, int object, const std::set<int>& fixed) {
  DepthSearch ds = depth_search(w);
  return depth(ds, object, fixed);
}

ReachAnswer Reasoner::reach_removable(const WorldView& w, Arm arm, int object, const Pose& at, const std::set<int>& fixed) {
  ReachAnswer out;
  WorldView placed = w;
  placed.poses[object] = at;
  placed.present[object] = true;
  DepthSearch ds = depth_search(placed);
  ds.excluded.insert(object);
  const Blocked b = best_blocked(ds, arm, object, fixed);
  out.grasp = b.grasp;
  out.kinematic = b.grasp >= 0;
  out.ok = b.grasp >= 0 && b.count == 0;
  if (!out.ok) out.blockers = b.blockers;
  return out;
}

TransferChoice Reasoner::transfer(const WorldView& w, Arm arm, int object, const Pose& from, const Pose& to,
                                  std::optional<int> held_grasp) {
  std::vector<int> candidates =
      held_grasp ? std::vector<int>{*held_grasp} : candidate_grasps(arm, from, grasps_[object], params_.max_grasps);
  // A held object needs no pick check: a stand-in that is always free.
  static const PickMotion kHeld = [] {
    PickMotion m;
    m.kinematic = true;
    return m;
  }();
  return choose_transfer_grasp(
      candidates,
      [&](int g) -> const PickMotion& { return held_grasp ? kHeld : pick(w, arm, object, from, g); },
      [&](int g) -> const PlaceMotion& { return place(w, arm, object, to, g); });
}

PlacementResult Reasoner::placement(int object, const Pose& current, PlacementRequest request) {
  ScopedTimer sw(stats_.seconds), part(stats_.spatial_seconds);
  ++stats_.placements;
  request.seed ^= seed_ * 0x94D049BB133111EBull;
  return sample_placement(problem_.movable[object], current, request);
}

}  // namespace htamp::reasoning
