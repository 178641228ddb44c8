// Alg. 1 of the paper, RelaxGeomReas(W, a): the relaxed geometric reasoning for one action of FF's relaxed
// plan in the relaxed world W of a walk over that plan (Alg. 2, tamp/geometric_checker.h). A Move asks for
// reachability (a collision-free grasp of the object where it stands), a MoveHolding for a placement at
// its destination slot (spatial reasoning, sampling the slot if it has no pose yet) and a grasp valid at
// both ends (manipulation). A failure is handed to the walk as the facts to add: isCrit(o, Q) for the
// movable objects in the way, else UnReach(arm, Q), or Infeas(Pos, o) when no placement works; objects in
// the way only where the walk itself carried them have their slots sampled again instead.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tamp/hybrid_context.h"

namespace htamp::tamp {

enum class Learned { IsCrit, UnReach, Infeas };

// One walk over a relaxed plan: its relaxed world, and what it does with what Alg. 1 finds.
struct RelaxedWalk {
  const task::State& s;
  const DecodedState& d;
  WorldView world;             // the state's, with every carried object at the slot it was carried to
  const Realized* real;        // the grasps of the held objects (HtampContext::realized_of), or null
  bool may_resample;           // misplaced carried objects may have their slots sampled again
  std::map<int, int> carried;  // object -> the slot an earlier relaxed action carried it to

  RelaxedWalk(const task::State& state, const DecodedState& decoded, WorldView w, const Realized* realized,
              bool resample_allowed)
      : s(state), d(decoded), world(std::move(w)), real(realized), may_resample(resample_allowed) {}
  virtual ~RelaxedWalk() = default;
  // Adds the facts (all of one kind) not yet in the state; true (the walk stops, rejected) if there were any.
  virtual bool reject(const std::vector<std::optional<task::FactId>>& facts, Learned kind) = 0;
  // Forgets the slots the walk carried `misplaced` to; the walk stops and is redone.
  virtual void resample(const std::vector<int>& misplaced) = 0;
};

class RelaxedGeometricReasoning {
 public:
  explicit RelaxedGeometricReasoning(HtampContext& context);
  // Alg. 1 for one relaxed action. True: the walk stops here (it rejected or resampled).
  bool move(RelaxedWalk& walk, const ActionRef& r);          // reachability
  bool move_holding(RelaxedWalk& walk, const ActionRef& r);  // spatial, then manipulation

 private:
  HtampContext& ctx_;
  std::set<int> goal_objects_;  // objects the goal holds
};

// Samples a slot's pose for `object` carried by `arm` so that the transfer from `from` works (spatial then
// manipulation reasoning, up to SlotParams::attempts times); assigns it on success. Shared with the lazy
// motion planner. Returns the transfer grasp, or -1 (always for an object's start slot: its pose is the
// problem's); `placed` (optional): spatial reasoning found a place (a start slot is one);
// `blockers` (optional): the movable objects in the way of the failed transfers, `pick_blockers` (optional)
// those of them in the way at the pick.
int sample_slot(HtampContext& ctx, const WorldView& world, int arm, int object, int slot, const Pose& from,
                std::optional<int> held_grasp, bool* placed = nullptr, std::set<std::string>* blockers = nullptr,
                std::set<std::string>* pick_blockers = nullptr);

}  // namespace htamp::tamp
