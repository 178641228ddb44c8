#include "tamp/clutter_witness.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "core/error.h"
#include "tamp/htamp_planner.h"
#include "tamp/hybrid_context.h"
#include "tamp/symbolic_task.h"
#include "tamp/task_geometry.h"
#include "task/successor.h"

namespace htamp::tamp {

namespace {

using geometry::arm_of;
using geometry::Arm;

uint64_t mix(uint64_t a, uint64_t b) {
  uint64_t h = (a ^ (b + 0x9E3779B97F4A7C15ull + (a << 6) + (a >> 2))) * 0xBF58476D1CE4E5B9ull;
  return h ^ (h >> 31);
}

SymbolicOptions witness_symbols() {
  SymbolicOptions o;
  o.away_slots = 3;  // an object may be moved again (a placed one in the way, a place the hand cannot leave)
  return o;
}

// Builds one witness: the symbolic task of the scene (for the lazy motion planner's transitions) and the
// constructive loop over it.
class WitnessBuilder {
 public:
  WitnessBuilder(const scene::ClutterScene& scene, const geometry::RobotModel& robot, const WitnessOptions& options)
      : problem_(scene.problem),
        options_(options),
        reach_(arm_reach(problem_, robot, options.motion)),
        symbolic_(build_symbolic_task(problem_, reach_, witness_symbols())),
        geometry_(symbolic_),
        reasoner_(problem_, robot, options.motion, options.seed),
        slots_(geometry_, problem_, SlotParams{}),
        ctx_{problem_, geometry_, reasoner_, slots_, {}, {}},
        start_(task::initial_state(symbolic_.task)),
        state_(start_),
        validator_(ctx_, robot, start_, rrt_settings(options)),
        target_(reasoner_.object_index(scene.target)),
        slot_(problem_.movable.size(), 0) {
    reasoner_.set_arm_reach(reach_);
    for (task::ActionId a = 0; a < symbolic_.task.num_actions(); ++a) {
      const ActionRef r = geometry_.action(a);
      if (r.kind != ActionRef::Kind::Other) actions_[{static_cast<int>(r.kind), r.arm, r.object}].push_back(a);
    }
  }

  ClutterWitness run();

 private:
  static MotionSettings rrt_settings(const WitnessOptions& o) {
    MotionSettings m = o.rrt;
    m.seed = o.seed;
    return m;
  }
  const WorldView& world() const { return ctx_.realized_of(state_)->world; }
  bool commit(ActionRef::Kind kind, int arm, int object, int from_slot, int to_slot);
  bool free_pick(int arm, int object) {
    return reach_[object][arm] && reasoner_.reach(world(), arm_of(arm), object, world().poses[object]).ok;
  }
  std::vector<int> arms_by_side(int object) const;
  bool take_target(ClutterWitness& w);
  struct GraspRef {
    int object = -1, arm = 0, grasp = -1;
  };
  std::optional<int> next_removal(int object, int depth, std::set<int>& visited, std::vector<GraspRef>& chain);
  bool stays_out_of_the_way(int object, const Pose& place);
  bool remove(int object, ClutterWitness& w);
  bool carry_away(int object, int arm, int grasp, int attempt_base);
  std::optional<std::pair<Pose, int>> place_for(int object, int arm, std::optional<int> held, int attempt);

  const scene::Problem& problem_;
  WitnessOptions options_;
  std::vector<std::array<bool, 2>> reach_;
  SymbolicTask symbolic_;
  TaskGeometry geometry_;
  reasoning::Reasoner reasoner_;
  SlotTable slots_;
  HtampContext ctx_;
  task::State start_, state_;
  LazyMotionValidator validator_;
  int target_;
  std::vector<int> slot_;  // per object: the slot it stands at now
  std::map<std::array<int, 3>, std::vector<task::ActionId>> actions_;  // by (kind, arm, object)
  std::vector<task::ActionId> plan_;
  std::vector<GraspRef> chain_;  // the grasps the object being removed is in the way of (target first)
  // Why the last removal failed: placements without a sample, without a transfer grasp; refused motions.
  struct Misses {
    int no_place = 0, no_transfer = 0, in_way = 0, move = 0, pickup = 0, carry = 0, putdown = 0;
  } misses_;
};

// The first applicable action of that kind, arm, object and slots (-1: any) through the lazy motion
// planner; on acceptance the state moves on.
bool WitnessBuilder::commit(ActionRef::Kind kind, int arm, int object, int from_slot, int to_slot) {
  auto it = actions_.find({static_cast<int>(kind), arm, object});
  if (it == actions_.end()) return false;
  for (task::ActionId a : it->second) {
    const ActionRef r = geometry_.action(a);
    if ((from_slot >= 0 && r.from_slot != from_slot) || (to_slot >= 0 && r.to_slot != to_slot)) continue;
    if (!task::is_applicable(symbolic_.task, state_, a)) continue;
    const task::State next = task::apply(symbolic_.task, state_, a);
    if (!validator_.check(state_, a, next).accepted) return false;
    plan_.push_back(a);
    state_ = next;
    return true;
  }
  return false;
}

// Both arms, the one on the object's side of the table first.
std::vector<int> WitnessBuilder::arms_by_side(int object) const {
  return world().poses[object].translation().y() >= 0 ? std::vector<int>{0, 1} : std::vector<int>{1, 0};
}

bool WitnessBuilder::take_target(ClutterWitness& w) {
  std::array<bool, 2> free{};
  for (int arm = 0; arm < 2; ++arm) free[arm] = free_pick(arm, target_);
  for (int arm : arms_by_side(target_)) {
    if (!free[arm]) continue;
    if (!commit(ActionRef::Kind::Move, arm, target_, -1, 0)) continue;
    if (commit(ActionRef::Kind::Pickup, arm, target_, 0, -1)) {
      w.target_arm = arm;
      w.target_free_pick = free;
      return true;
    }
    if (!commit(ActionRef::Kind::Retreat, arm, -1, -1, -1)) return false;
  }
  return false;
}

// An object in the way of `object` (of the least blocked grasp of each arm that reaches it) that some arm
// can pick now, searching blockers of blockers up to max_depth; `chain` receives the grasps it is in the
// way of, the target's first.
std::optional<int> WitnessBuilder::next_removal(int object, int depth, std::set<int>& visited,
                                                std::vector<GraspRef>& chain) {
  if (depth > options_.max_depth) return std::nullopt;
  const std::set<int> fixed = object == target_ ? std::set<int>{} : std::set<int>{target_};
  std::vector<std::pair<GraspRef, std::set<std::string>>> ways;
  for (int arm : arms_by_side(object)) {
    if (!reach_[object][arm]) continue;
    const reasoning::ReachAnswer ra =
        reasoner_.reach_removable(world(), arm_of(arm), object, world().poses[object], fixed);
    if (ra.grasp >= 0 && !ra.blockers.empty()) ways.push_back({GraspRef{object, arm, ra.grasp}, ra.blockers});
  }
  std::stable_sort(ways.begin(), ways.end(), [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
  std::vector<std::pair<int, GraspRef>> deeper;
  for (const auto& [grasp, blockers] : ways) {
    for (const std::string& name : blockers) {
      const int b = reasoner_.object_index(name);
      if (b < 0 || b == target_ || !visited.insert(b).second) continue;
      if (free_pick(0, b) || free_pick(1, b)) {
        chain.push_back(grasp);
        return b;
      }
      deeper.push_back({b, grasp});
    }
  }
  for (const auto& [b, grasp] : deeper) {
    chain.push_back(grasp);
    if (std::optional<int> r = next_removal(b, depth + 1, visited, chain)) return r;
    chain.pop_back();
  }
  return std::nullopt;
}

// Put at `place`, is the object out of the way of every grasp it is removed for?
bool WitnessBuilder::stays_out_of_the_way(int object, const Pose& place) {
  WorldView w = world();
  w.poses[object] = place;
  for (const GraspRef& g : chain_) {
    const reasoning::PickMotion& m = reasoner_.pick(w, arm_of(g.arm), g.object, w.poses[g.object], g.grasp);
    if (m.contacts.movable.count(problem_.movable[object].name)) return false;
  }
  return true;
}

// A place on the arm's side of the table, clear of the objects standing there now and of the target's
// surroundings, with a grasp that picks the object where it stands and puts it down there (held: the grasp
// the object is already held with).
std::optional<std::pair<Pose, int>> WitnessBuilder::place_for(int object, int arm, std::optional<int> held,
                                                              int attempt) {
  const WorldView& w = world();
  reasoning::PlacementRequest req;
  const double sign = arm == 0 ? 1.0 : -1.0;
  const double y0 = -options_.place_y_inner * sign, y1 = options_.place_y_outer * sign;
  req.center = Eigen::Vector2d(0.5 * (options_.place_x_min + options_.place_x_max), 0.5 * (y0 + y1));
  req.size = Eigen::Vector2d(options_.place_x_max - options_.place_x_min, std::abs(y1 - y0));
  const Pose& from = w.poses[object];
  req.surface_z = problem_.table.top_z;
  for (size_t o = 0; o < problem_.movable.size(); ++o)
    if (static_cast<int>(o) != object && w.present[o])
      req.occupied.push_back({problem_.movable[o].name, scene::solid_at(problem_.movable[o], w.poses[o])});
  const Eigen::Vector2d t = problem_.movable[target_].pose.translation().head<2>();
  for (double back = 0; back <= options_.keep_out_corridor + 1e-9; back += 0.5 * options_.keep_out_radius)
    req.keep_out.emplace_back(t - Eigen::Vector2d(back, 0), options_.keep_out_radius);
  req.gap = options_.place_gap;
  req.samples = options_.place_samples;
  // Every other attempt turns the object with its bearing from the shoulder (the hand keeps its direction
  // relative to the arm), the others keep its yaw (the hand keeps its direction in the world).
  req.hand_from = reasoning::shoulder_xy(arm_of(arm));
  if (attempt % 2 == 0) req.yaw_pivot = req.hand_from;
  req.seed = mix(mix(options_.seed, static_cast<uint64_t>(object) * 4 + static_cast<uint64_t>(arm)),
                 static_cast<uint64_t>(plan_.size()) * 64 + static_cast<uint64_t>(attempt));
  const reasoning::PlacementResult p = reasoner_.placement(object, from, req);
  if (!p.ok) {
    ++misses_.no_place;
    return std::nullopt;
  }
  const reasoning::TransferChoice c = reasoner_.transfer(w, arm_of(arm), object, from, p.pose, held);
  if (!c.ok) {
    ++misses_.no_transfer;
    return std::nullopt;
  }
  if (!stays_out_of_the_way(object, p.pose)) {
    ++misses_.in_way;
    return std::nullopt;
  }
  return std::make_pair(p.pose, c.grasp);
}

// With the object in the hand: to a place on the arm's side and down, the arm home. A place the hand
// cannot leave (no retreat or way home) is left for another one, held.
bool WitnessBuilder::carry_away(int object, int arm, int grasp, int attempt_base) {
  const int last = static_cast<int>(symbolic_.objects[object].slots.size()) - 1;
  int from = slot_[object];
  // The place chosen with the pick first (its pose is assigned), then new ones for the grasp held.
  for (int attempt = -1; attempt < options_.place_attempts && from < last; ++attempt) {
    if (attempt >= 0) {
      const auto place = place_for(object, arm, grasp, attempt_base + attempt);
      if (!place) continue;
      slots_.assign(object, from + 1, place->first);
    }
    if (!commit(ActionRef::Kind::MoveHolding, arm, object, from, from + 1)) {
      ++misses_.carry;
      continue;
    }
    ++from;
    if (commit(ActionRef::Kind::PutDown, arm, object, -1, from)) {
      slot_[object] = from;
      return true;
    }
    ++misses_.putdown;
  }
  return false;
}

bool WitnessBuilder::remove(int object, ClutterWitness& w) {
  const int from = slot_[object];
  misses_ = {};
  if (from + 1 >= static_cast<int>(symbolic_.objects[object].slots.size())) return false;  // moved too often
  WitnessRemoval record;
  record.object = problem_.movable[object].name;
  record.reach = reach_[object];
  for (int arm = 0; arm < 2; ++arm) record.free_pick[arm] = free_pick(arm, object);
  for (int arm : arms_by_side(object)) {
    if (!record.free_pick[arm]) continue;
    for (int attempt = 0; attempt < options_.place_attempts; ++attempt) {
      const auto place = place_for(object, arm, std::nullopt, attempt);
      if (!place) continue;
      // The grasp that reaches both ends: the lazy motion planner's Move tries it first.
      slots_.assign(object, from + 1, place->first);
      ctx_.transfer_grasp[{object, from, arm}] = place->second;
      if (!commit(ActionRef::Kind::Move, arm, object, -1, from)) {
        ++misses_.move;
        continue;
      }
      if (!commit(ActionRef::Kind::Pickup, arm, object, from, -1)) {
        ++misses_.pickup;
        if (!commit(ActionRef::Kind::Retreat, arm, -1, -1, -1)) return false;
        continue;
      }
      const int held = ctx_.realized_of(state_)->held_grasp[arm];
      if (!carry_away(object, arm, held, options_.place_attempts)) return false;
      record.arm = arm;
      w.removals.push_back(record);
      return true;
    }
  }
  return false;
}

std::string removed_list(const ClutterWitness& w) {
  std::string out;
  for (const WitnessRemoval& r : w.removals) out += (out.empty() ? "; removed " : ", ") + r.object;
  return out;
}

ClutterWitness WitnessBuilder::run() {
  ClutterWitness w;
  for (int round = 0; round <= options_.max_removals; ++round) {
    if (take_target(w)) {
      std::optional<plan::HybridPlan> plan = replay_hybrid_plan(problem_, symbolic_.task, validator_, start_, plan_, &w.actions);
      if (!plan) {
        w.failure = "a committed transition has no motions";
        return w;
      }
      w.plan = std::move(*plan);
      w.ok = true;
      return w;
    }
    std::set<int> visited;
    chain_.clear();
    const std::optional<int> next = next_removal(target_, 0, visited, chain_);
    if (!next) {
      w.failure = "after " + std::to_string(w.removals.size()) + " removals no object in the target's way can be picked";
      return w;
    }
    if (!remove(*next, w)) {
      w.failure = "no free place or motion to carry " + problem_.movable[*next].name + " away (removal " +
                  std::to_string(w.removals.size() + 1) + "; tries without a place " +
                  std::to_string(misses_.no_place) + ", without a transfer grasp " + std::to_string(misses_.no_transfer) +
                  ", in the way again " + std::to_string(misses_.in_way) +
                  ", refused move " + std::to_string(misses_.move) + ", pickup " + std::to_string(misses_.pickup) +
                  ", carry " + std::to_string(misses_.carry) + ", put down " + std::to_string(misses_.putdown) + ")" +
                  removed_list(w);
      return w;
    }
  }
  w.failure = "more than " + std::to_string(options_.max_removals) + " removals";
  return w;
}

}  // namespace

bool ClutterWitness::needs_both_arms() const {
  std::array<bool, 2> alone{};
  for (const WitnessRemoval& r : removals)
    if (!r.free_pick[1 - r.arm]) alone[r.arm] = true;
  if (target_arm >= 0 && !target_free_pick[1 - target_arm]) alone[target_arm] = true;
  return alone[0] && alone[1];
}

ClutterWitness build_clutter_witness(const scene::ClutterScene& scene, const geometry::RobotModel& robot,
                                     const WitnessOptions& options) {
  WitnessBuilder builder(scene, robot, options);
  return builder.run();
}

WitnessOptions closer_places(WitnessOptions base) {
  base.keep_out_radius *= 0.5;
  base.keep_out_corridor *= 0.5;
  return base;
}

WitnessOptions tight_places(WitnessOptions base) {
  base.place_gap = 0.008;
  base.place_samples *= 2;
  return base;
}

WitnessedClutter generate_witnessed_clutter(const scene::ClutterParams& params, const geometry::RobotModel& robot,
                                            const WitnessedClutterOptions& options) {
  WitnessedClutter out;
  int scenes = 0;
  for (std::size_t search = 0; search < options.searches.size(); ++search) {
    const WitnessSearch& ws = options.searches[search];
    for (int v = ws.first_variant; v < ws.first_variant + ws.variants; ++v, ++scenes) {
      scene::ClutterParams p = params;
      p.variant = params.variant + static_cast<uint64_t>(v);
      scene::ClutterScene s = scene::generate_clutter(p);
      ClutterWitness w = build_clutter_witness(s, robot, ws.options);
      std::string why = w.ok ? "" : w.failure;
      if (w.ok && options.judge) why = options.judge(s.problem, w.plan);
      if (why.empty()) {
        out.scene = std::move(s);
        out.witness = std::move(w);
        out.variant = p.variant;
        out.search = static_cast<int>(search);
        return out;
      }
      out.rejected.push_back((search > 0 ? "search " + std::to_string(search) + ", " : std::string()) + "variant " +
                             std::to_string(p.variant) + ": " + why);
    }
  }
  std::string why;
  for (const std::string& r : out.rejected) why += "\n  " + r;
  throw InputError("clutter: none of the " + std::to_string(scenes) + " scenes searched for N = " +
                   std::to_string(params.objects) + ", seed " + std::to_string(params.seed) + " has a witness (" +
                   std::to_string(options.searches.size()) + " searches):" + why);
}

}  // namespace htamp::tamp
