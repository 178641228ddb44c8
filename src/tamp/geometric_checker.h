// The geometric heuristic of HTAMP (paper section 6, Alg. 2, RPG(S, G)): a RelaxedPlanChecker that walks
// FF's relaxed plan layer by layer in a relaxed world (the state's geometry, objects that earlier relaxed
// actions carried away standing where they were carried) and runs Alg. 1 (tamp/relaxed_geometric_reasoning.h)
// on every Move and MoveHolding. The first failure ends the walk with the facts to add (isCrit, UnReach,
// Infeas), which are counted, narrated and (isCrit) kept in the lemma store; a walk that resampled slots
// is done again.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tamp/hybrid_context.h"
#include "tamp/relaxed_geometric_reasoning.h"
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
  struct Pass;  // one walk over the relaxed plan (a RelaxedWalk) and the verdict being built
  task::RelaxedPlanCheck check_once(const task::State& s, const task::Evaluation& relaxed, bool may_resample,
                                    bool& resampled);
  // Adds the facts (all of one kind) not yet in the state; true (rejected) if there were any. They count
  // in their kind's stats_, and isCrit facts also go to the lemma store.
  bool reject(Pass& p, const std::vector<std::optional<task::FactId>>& facts, Learned kind);
  // Forgets the slots the relaxed plan carried `misplaced` to, so that the caller samples them again.
  void resample(Pass& p, const std::vector<int>& misplaced);

  HtampContext& ctx_;
  RelaxedGeometricReasoning alg1_;
  CheckerStats stats_;
  uint64_t placement_ = 0;  // LemmaStore::placement_key of the state being checked
  bool keep_ = false;       // its isCrit facts go to the lemma store
};

}  // namespace htamp::tamp
