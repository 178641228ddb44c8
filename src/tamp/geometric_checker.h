// The geometric heuristic of HTAMP (paper section 6, Alg. 2, with Alg. 1 for each action): a
// RelaxedPlanChecker that walks FF's relaxed plan layer by layer in a relaxed world (the state's geometry,
// objects that earlier relaxed actions carried away standing where they were carried), and asks the
// reasoner about every Move (reachability: a collision-free grasp) and MoveHolding (spatial: a placement;
// manipulation: a grasp valid at both ends). On the first failure it names the facts to add: isCrit(o, Q)
// for the movable objects in the way, else UnReach(arm, Q), or Infeas(Pos, o) when no placement works.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tamp/hybrid_context.h"
#include "task/checked_heuristic.h"

namespace htamp::tamp {

struct CheckerStats {
  long checks = 0, rejections = 0, iscrit = 0, unreach = 0, infeas = 0;
  long recalled = 0;  // rejections answered from the lemma store (no geometry asked)
  long facts = 0;     // facts learned from geometry (isCrit, UnReach, Infeas)
};

class GeometricChecker : public task::RelaxedPlanChecker {
 public:
  explicit GeometricChecker(HtampContext& context);
  task::RelaxedPlanCheck check(const task::State& s, const task::Evaluation& relaxed) override;
  const CheckerStats& stats() const { return stats_; }

 private:
  static constexpr int kResamplePasses = 4;  // relaxed-plan checks redone after resampling bad slots
  struct Pass;  // one walk over the relaxed plan: its relaxed world and the verdict being built
  task::RelaxedPlanCheck check_once(const task::State& s, const task::Evaluation& relaxed, bool may_resample,
                                    bool& resampled);
  // Alg. 1 for one relaxed action. True: the walk stops here, with p's verdict.
  bool check_move(Pass& p, const ActionRef& r);          // reachability
  bool check_move_holding(Pass& p, const ActionRef& r);  // spatial, then manipulation
  enum class Learned { IsCrit, UnReach, Infeas };
  // Adds the facts (all of one kind) not yet in the state; true (rejected) if there were any. They count
  // in their kind's stats_, and isCrit facts also go to the lemma store.
  bool reject(Pass& p, const std::vector<std::optional<task::FactId>>& facts, Learned kind);
  // Forgets the slots the relaxed plan carried `misplaced` to, so that the caller samples them again.
  void resample(Pass& p, const std::vector<int>& misplaced);

  HtampContext& ctx_;
  CheckerStats stats_;
  uint64_t placement_ = 0;  // LemmaStore::placement_key of the state being checked
  bool keep_ = false;       // its isCrit facts go to the lemma store
  std::set<int> goal_objects_;  // objects the goal holds
};

// Samples a slot's pose for `object` carried by `arm` so that the transfer from `from` works (spatial then
// manipulation reasoning, up to SlotParams::attempts times); assigns it on success. Shared with the lazy
// motion planner. Returns the transfer grasp, or -1; `placed` (optional): spatial reasoning found a place;
// `blockers` (optional): the movable objects in the way of the failed transfers.
int sample_slot(HtampContext& ctx, const WorldView& world, int arm, int object, int slot, const Pose& from,
                std::optional<int> held_grasp, bool* placed = nullptr, std::set<std::string>* blockers = nullptr);

}  // namespace htamp::tamp
