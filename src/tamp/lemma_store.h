// Learned isCrit facts that outlive the state they were learned in (the paper's UpdateInitState, Alg. 3):
// keyed by where every object stands — the geometry they depend on — so that sibling states (the same
// placements, other arm positions) and later trials get them without asking the geometry again. Only
// isCrit facts from relaxed geometric reasoning are kept: they name movable objects in the way of a grasp
// or a placement in that geometry. Facts with transient causes (the other arm's posture, a motion
// planner's budget, one round of slot sampling) stay with the state that learned them.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "reasoning/world_view.h"
#include "task/task.h"

namespace htamp::tamp {

class LemmaStore {
 public:
  // The placements of a world: which objects stand where (the arms left out).
  static uint64_t placement_key(const reasoning::WorldView& world);
  void learn(uint64_t placement, task::FactId fact);
  // The facts learned under that placement (empty if none).
  const std::vector<task::FactId>& facts(uint64_t placement) const;
  long size() const { return count_; }

 private:
  std::map<uint64_t, std::vector<task::FactId>> facts_;
  long count_ = 0;
};

}  // namespace htamp::tamp
