#include "tamp/relaxed_geometric_reasoning.h"

#include <cstdio>

namespace htamp::tamp {

namespace {

using geometry::arm_of;

// The grasp `r` carries its object with when it is already chosen: the one it is held with, or, the arm
// standing at the object's pre-grasp, the pending one.
std::optional<int> carried_grasp(const Realized* real, const DecodedState& d, const ActionRef& r) {
  if (!real) return std::nullopt;
  if (real->held[r.arm] == r.object) return real->held_grasp[r.arm];
  if (real->held[r.arm] < 0 && real->pending_grasp[r.arm] >= 0 && !d.at[r.arm].home && d.at[r.arm].object == r.object)
    return real->pending_grasp[r.arm];
  return std::nullopt;
}

}  // namespace

int sample_slot(HtampContext& ctx, const WorldView& world, int arm, int object, int slot, const Pose& from,
                std::optional<int> held_grasp, bool* placed, std::set<std::string>* blockers,
                std::set<std::string>* pick_blockers) {
  const Slot::Kind kind = ctx.geometry.symbolic().objects[object].slots[slot].kind;
  // An object's start slot is where the problem has it: a place, never sampled (every state that has the
  // object there means that pose).
  if (placed) *placed = kind == Slot::Kind::Initial;
  if (kind == Slot::Kind::Initial) return -1;
  const SlotParams& sp = ctx.slots.params();
  const uint64_t round = static_cast<uint64_t>(ctx.slots.next_round(object, slot));
  const bool away = kind == Slot::Kind::Away;
  bool any_place = false;
  // The tries at the slots' gap; for an away slot none of whose samples was clear, the same tries with
  // tight places (SlotTable::request).
  const int passes = away && sp.tight_gap > 0 && sp.tight_gap < sp.gap ? 2 : 1;
  for (int k = 0; k < passes * sp.attempts; ++k) {
    const int pass = k / sp.attempts, attempt = k % sp.attempts;
    if (pass > 0 && any_place) break;
    const uint64_t seed = (static_cast<uint64_t>(object) << 40) ^ (static_cast<uint64_t>(slot) << 32) ^
                          (round << 16) ^ (static_cast<uint64_t>(arm) << 8) ^ static_cast<uint64_t>(attempt);
    reasoning::PlacementRequest req = ctx.slots.request(object, slot, arm, seed, &world, pass > 0);
    // The grasp is given (the object is in the hand): the first tries stay near where it was picked, where
    // the same hand orientation is known to be reachable.
    if (held_grasp && attempt < sp.near_pick_attempts && away) {
      const Eigen::Vector2d lo = (req.center - 0.5 * req.size).cwiseMax(from.translation().head<2>() - Eigen::Vector2d(0.12, 0.12));
      const Eigen::Vector2d hi = (req.center + 0.5 * req.size).cwiseMin(from.translation().head<2>() + Eigen::Vector2d(0.12, 0.12));
      if ((hi - lo).minCoeff() > 0.02) {
        req.center = 0.5 * (lo + hi);
        req.size = hi - lo;
      }
    }
    // Every other try keeps the object's yaw (the hand keeps its direction in the world) instead of
    // turning it with its bearing from the shoulder: some grasps reach one, some the other.
    if (sp.alternate_yaw && attempt % 2 == 1 && away)
      req.yaw_pivot.reset();
    const reasoning::PlacementResult p = ctx.reasoner.placement(object, from, req);
    if (!p.ok) continue;
    any_place = true;
    if (placed) *placed = true;
    const reasoning::TransferChoice t = ctx.reasoner.transfer(world, arm_of(arm), object, from, p.pose, held_grasp);
    if (ctx.log) {
      std::string names;
      for (const std::string& b : t.blockers) names += " " + b;
      std::fprintf(ctx.log, "  slot %s/%d attempt %d at %.3f %.3f: transfer ok %d kinematic %d blockers %zu%s (at the pick %zu)\n",
                   ctx.problem.movable[object].name.c_str(), slot, attempt, p.pose.translation().x(),
                   p.pose.translation().y(), t.ok, t.kinematic, t.blockers.size(), names.c_str(), t.pick_blockers.size());
    }
    if (t.ok) {
      ctx.slots.assign(object, slot, p.pose);
      return t.grasp;
    }
    if (blockers) blockers->insert(t.blockers.begin(), t.blockers.end());
    if (pick_blockers) pick_blockers->insert(t.pick_blockers.begin(), t.pick_blockers.end());
  }
  return -1;
}

RelaxedGeometricReasoning::RelaxedGeometricReasoning(HtampContext& context) : ctx_(context) {
  for (const scene::Literal& l : context.problem.goal)
    if (l.predicate == scene::Literal::Predicate::Holding) goal_objects_.insert(context.reasoner.object_index(l.args.at(1)));
}

bool RelaxedGeometricReasoning::move(RelaxedWalk& p, const ActionRef& r) {
  const TaskGeometry& g = ctx_.geometry;
  const std::optional<Pose> at = ctx_.slots.pose(r.object, r.to_slot);
  if (!at) return false;  // a slot nothing has been carried to yet: nothing to check
  WorldView w = p.world;
  w.poses[r.object] = *at;
  w.present[r.object] = true;
  ctx_.slots.rules().clear_zone(r.object, r.to_slot, w);
  reasoning::ReachAnswer ans = ctx_.reasoner.reach_removable(w, arm_of(r.arm), r.object, *at, goal_objects_);
  // Unreachable only where the other arm stands now: the relaxed plan may send that arm home first.
  if (!ans.ok && ans.blockers.empty() && !reasoning::other_arm_home(w, arm_of(r.arm)))
    ans = ctx_.reasoner.reach_removable(reasoning::with_other_arm_home(w, arm_of(r.arm)), arm_of(r.arm), r.object, *at,
                                        goal_objects_);
  if (ans.ok) return false;
  if (ans.blockers.empty()) return p.reject({g.unreach(r.arm, r.object, r.to_slot)}, Learned::UnReach);
  // Blockers where the state has them are critical; blockers only the relaxed plan carried there say that
  // their new place is bad: it is sampled again.
  std::vector<std::optional<task::FactId>> facts;
  std::vector<int> misplaced;
  for (const std::string& name : ans.blockers) {
    const int b = ctx_.reasoner.object_index(name);
    if (p.carried.find(b) == p.carried.end()) facts.push_back(g.iscrit(b, r.object, r.to_slot, r.arm));
    else misplaced.push_back(b);
  }
  if (p.reject(facts, Learned::IsCrit)) return true;
  if (!misplaced.empty() && p.may_resample) {
    p.resample(misplaced);
    return true;
  }
  std::vector<std::optional<task::FactId>> infeas;
  for (int b : misplaced) infeas.push_back(g.infeas(b, p.carried[b]));
  return p.reject(infeas, Learned::Infeas);  // nothing new to learn: let the search find out
}

bool RelaxedGeometricReasoning::move_holding(RelaxedWalk& p, const ActionRef& r) {
  const TaskGeometry& g = ctx_.geometry;
  const Pose from = ctx_.slots.pose(r.object, r.from_slot).value_or(p.world.poses[r.object]);
  const std::optional<int> held = carried_grasp(p.real, p.d, r);
  WorldView w = p.world;
  w.poses[r.object] = from;
  w.present[r.object] = !held.has_value();
  ctx_.slots.rules().clear_zone(r.object, r.to_slot, w);
  ctx_.slots.rules().clear_zone(r.object, r.from_slot, w);
  ctx_.slots.rules().clear_stacked_on(r.object, r.to_slot, w);
  if (!held) ctx_.slots.rules().clear_known_blockers(p.s, r.object, r.from_slot, r.arm, w);
  ctx_.slots.rules().clear_known_blockers(p.s, r.object, r.to_slot, r.arm, w);
  std::optional<Pose> to = ctx_.slots.pose(r.object, r.to_slot);
  if (!to && ctx_.slots.rules().waits_for_bottom(r.object, r.to_slot)) return false;
  int grasp = -1;
  if (!to) {
    bool placed = false;
    std::set<std::string> blockers, pick_blockers;
    grasp = sample_slot(ctx_, w, r.arm, r.object, r.to_slot, from, held, &placed, &blockers, &pick_blockers);
    // Out of reach only with the other arm where it stands now: the relaxed plan may send it home first.
    if (grasp < 0 && blockers.empty() && pick_blockers.empty() && !reasoning::other_arm_home(w, arm_of(r.arm)))
      grasp = sample_slot(ctx_, reasoning::with_other_arm_home(w, arm_of(r.arm)), r.arm, r.object, r.to_slot, from, held,
                          &placed, &blockers, &pick_blockers);
    if (grasp < 0) {
      // In the way only where the relaxed plan carried them: an order the search has to find, not a fact
      // about this arm; their places are sampled again, else nothing is learned.
      std::vector<int> misplaced;
      for (const std::string& name : blockers) {
        const int b = ctx_.reasoner.object_index(name);
        if (p.carried.count(b)) misplaced.push_back(b);
      }
      if (!misplaced.empty()) {
        if (!p.may_resample) return false;
        p.resample(misplaced);
        return true;
      }
      // Places exist and the grasps that would carry the object there are blocked at the pick by objects
      // standing where the state has them: they must leave first (isCrit for the pick), as for the move.
      if (!held && placed) {
        std::vector<std::optional<task::FactId>> facts;
        for (const std::string& name : pick_blockers)
          facts.push_back(g.iscrit(ctx_.reasoner.object_index(name), r.object, r.from_slot, r.arm));
        if (p.reject(facts, Learned::IsCrit)) return true;
      }
      // Places exist but this arm cannot carry the object there: UnReach; no place at all: Infeas.
      if (ctx_.slots.rules().resampled_on_failure(r.object, r.to_slot)) return false;
      return placed ? p.reject({g.unreach(r.arm, r.object, r.to_slot)}, Learned::UnReach)
                    : p.reject({g.infeas(r.object, r.to_slot)}, Learned::Infeas);
    }
    to = ctx_.slots.pose(r.object, r.to_slot);
  } else {
    reasoning::TransferChoice t = ctx_.reasoner.transfer(w, arm_of(r.arm), r.object, from, *to, held);
    if (!t.ok && t.blockers.empty() && !reasoning::other_arm_home(w, arm_of(r.arm)))
      t = ctx_.reasoner.transfer(reasoning::with_other_arm_home(w, arm_of(r.arm)), arm_of(r.arm), r.object, from, *to, held);
    if (!t.ok && (held || ctx_.slots.rules().resampled_on_failure(r.object, r.to_slot)) && p.d.slot[r.object] != r.to_slot) {
      // Carried with a grasp that does not fit this slot: the slot moves (nothing stands there).
      t.grasp = sample_slot(ctx_, w, r.arm, r.object, r.to_slot, from, held);
      t.ok = t.grasp >= 0;
      if (t.ok) to = ctx_.slots.pose(r.object, r.to_slot);
    }
    if (!t.ok) {
      std::vector<std::optional<task::FactId>> facts;
      for (const std::string& b : t.blockers)
        if (b != ctx_.problem.movable[r.object].name)
          facts.push_back(g.iscrit(ctx_.reasoner.object_index(b), r.object, r.to_slot, r.arm));
      if (p.reject(facts, Learned::IsCrit)) return true;
      return !ctx_.slots.rules().resampled_on_failure(r.object, r.to_slot) &&
             p.reject({g.infeas(r.object, r.to_slot)}, Learned::Infeas);
    }
    grasp = t.grasp;
  }
  ctx_.transfer_grasp[{r.object, r.from_slot, r.arm}] = grasp;
  // The relaxed world in which the object was carried there.
  p.world.poses[r.object] = *to;
  p.world.present[r.object] = true;
  p.carried[r.object] = r.to_slot;
  return false;
}

}  // namespace htamp::tamp
